// Tests for stpik.
#include "control/stpik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "common/error.h"
#include "common/rng.h"
#include "control/tracker.h"
#include "scene/arm_description.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::control {
namespace {

using sim::ArmVector;

std::string ArmXml() {
  std::ifstream f(scene::ArmModelPath());
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The arm alone (no table), at home.
class ArmOnly : public ::testing::Test {
 protected:
  ArmOnly() : world_(scene::ComposedModel{ArmXml(), {}, {}}), kin_(world_) {}
  // Random reachable tool poses: random joint configurations around home, inside the joint
  // ranges with a margin, with the tool above the base and the links apart.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> RandomPoses(int count, uint64_t seed) {
    Rng rng(seed);
    Stpik probe(&kin_, StpikOptions{});
    std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> out;
    while (static_cast<int>(out.size()) < count) {
      ArmVector q = kin_.home();
      for (int k = 0; k < sim::kArmDof; ++k) {
        q[k] = std::clamp(q[k] + rng.Uniform(-0.45, 0.45), kin_.limits().lo[k] + 0.3,
                          kin_.limits().hi[k] - 0.3);
      }
      const StepResult s = probe.Solve(q, PoseTarget{});
      if (kin_.ToolPosition().z() < 0.15 || s.min_self_distance < 0.05) continue;
      out.emplace_back(kin_.ToolPosition(), kin_.ToolRotation());
    }
    return out;
  }
  sim::World world_;
  sim::ArmKinematics kin_;
};

TEST_F(ArmOnly, CheckModeReachesRandomPoses) {
  Stpik stpik(&kin_, StpikOptions{});
  kin_.SetQ(kin_.home());
  const Eigen::Vector3d p0 = kin_.ToolPosition();
  const Eigen::Matrix3d R0 = kin_.ToolRotation();
  int reached = 0;
  for (const auto& [p, R] : RandomPoses(50, 11)) {
    const TrackResult r = Check(stpik, kin_.home(), CartesianPath::Line(p0, R0, p, R));
    EXPECT_TRUE(r.ok()) << TrackStatusName(r.status) << ": " << r.reason;
    if (r.ok()) {
      EXPECT_LT(r.final_position_error, 0.001);
      EXPECT_LT(r.final_orientation_error, 1.0 * M_PI / 180.0);
      ++reached;
    }
  }
  EXPECT_EQ(reached, 50);
}

TEST_F(ArmOnly, ClosedLoopReachesRandomPoses) {
  StpikOptions o;
  o.position_tolerance = 0.005;
  o.orientation_tolerance = 3.0;
  Stpik stpik(&kin_, o);
  int reached = 0;
  for (const auto& [p, R] : RandomPoses(50, 12)) {
    world_.ResetHome();
    kin_.SetQ(kin_.home());
    const TrackResult r =
        Track(stpik, world_, CartesianPath::Line(kin_.ToolPosition(), kin_.ToolRotation(), p, R));
    EXPECT_TRUE(r.ok()) << TrackStatusName(r.status) << ": " << r.reason;
    reached += r.ok();
  }
  EXPECT_EQ(reached, 50);
}

TEST_F(ArmOnly, StopsAJointAtItsThresholdAndReportsTheResidual) {
  // a pose that needs joint 4 (elbow) folded past its 30 deg limit: the wrist-shoulder distance
  // fixes q4, and its mirror 2 pi - q4 is out of range too
  ArmVector q_bad = kin_.home();
  q_bad[3] = 0.30;
  kin_.SetQ(q_bad);
  const Eigen::Vector3d p = kin_.ToolPosition();
  const Eigen::Matrix3d R = kin_.ToolRotation();
  kin_.SetQ(kin_.home());
  StpikOptions o;
  Stpik stpik(&kin_, o);
  const TrackResult r =
      Check(stpik, kin_.home(), CartesianPath::Line(kin_.ToolPosition(), kin_.ToolRotation(), p, R));
  std::printf("%s: %s\n", TrackStatusName(r.status), r.reason.c_str());
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.status == TrackStatus::kNotReached || r.status == TrackStatus::kTrackingError)
      << TrackStatusName(r.status);
  EXPECT_NE(r.reason.find("joint_4"), std::string::npos) << r.reason;
  EXPECT_GT(r.final_position_error + r.final_orientation_error, 0.001);  // the residual
  for (const ArmVector& q : r.q) {
    for (int k = 0; k < sim::kArmDof; ++k) {
      ASSERT_GE(q[k], kin_.limits().lo[k]);
      ASSERT_LE(q[k], kin_.limits().hi[k]);
    }
  }
  EXPECT_NEAR(r.q.back()[3], kin_.limits().lo[3] + o.joint_margin, 0.01);
}

// The smallest clearance between the arm's capsules and an obstacle at q.
double Clearance(sim::ArmKinematics& kin, const ArmVector& q, const sim::ObstacleShape& o) {
  kin.SetQ(q);
  double closest = 1e9;
  Eigen::Vector3d a, b;
  for (const sim::ArmCapsule& c : kin.capsules()) {
    kin.CapsuleWorld(c, &a, &b);
    closest = std::min(closest, CapsuleObstacle(a, b, c.radius, o).distance);
  }
  return closest;
}

TEST_F(ArmOnly, KeepsClearanceFromAnObstacleInTheForearmsWay) {
  StpikOptions o;
  Stpik free_run(&kin_, o);
  kin_.SetQ(kin_.home());
  const Eigen::Vector3d p0 = kin_.ToolPosition();
  const Eigen::Matrix3d R0 = kin_.ToolRotation();
  const Eigen::Vector3d p1 = p0 + Eigen::Vector3d(0.0, 0.3, -0.1);
  const CartesianPath path = CartesianPath::Line(p0, R0, p1, R0);
  // a pole where the forearm (link 4) passes late in the unconstrained motion, clear of the
  // arm at the start and hit by the unconstrained motion
  const TrackResult unconstrained = Check(free_run, kin_.home(), path);
  ASSERT_TRUE(unconstrained.ok()) << unconstrained.reason;
  sim::ObstacleShape pole;
  pole.kind = sim::ObstacleShape::Kind::kCapsule;
  pole.name = "pole";
  pole.radius = 0.02;
  bool placed = false;
  for (double fraction = 0.5; fraction <= 1.0 && !placed; fraction += 0.05) {
    kin_.SetQ(unconstrained.q[static_cast<size_t>(fraction * path.duration() * o.rate)]);
    Eigen::Vector3d a, b;
    for (const sim::ArmCapsule& c : kin_.capsules()) {
      if (c.name == "link_4_col") kin_.CapsuleWorld(c, &a, &b);
    }
    const Eigen::Vector3d mid = 0.5 * (a + b);
    pole.a_W = mid - Eigen::Vector3d(0, 0, 0.05);
    pole.b_W = mid + Eigen::Vector3d(0, 0, 0.05);
    placed = Clearance(kin_, kin_.home(), pole) > o.obstacle_threshold + 0.02;
  }
  ASSERT_TRUE(placed);
  double swept = 1e9;
  for (const ArmVector& q : unconstrained.q) swept = std::min(swept, Clearance(kin_, q, pole));
  ASSERT_LT(swept, 0.0);

  Stpik stpik(&kin_, o);
  stpik.SetObstacles({pole});
  const TrackResult r = Check(stpik, kin_.home(), path);
  std::printf("with the pole: %s (%s), min clearance %.1f mm\n", TrackStatusName(r.status),
              r.reason.c_str(), r.min_obstacle_distance * 1e3);
  // the clearance task holds its threshold whatever happens to the path
  EXPECT_GT(r.min_obstacle_distance, o.obstacle_threshold - 0.002);
  for (const ArmVector& q : r.q) ASSERT_GT(Clearance(kin_, q, pole), o.obstacle_threshold - 0.002);
  if (!r.ok()) {
    // and the path it cannot follow is reported, naming the task that held the arm
    EXPECT_EQ(r.status, TrackStatus::kTrackingError);
    EXPECT_NE(r.reason.find("pole"), std::string::npos) << r.reason;
  }

  // in closed loop, with the pole in the simulation too: never a contact
  std::string xml = ArmXml();
  char geom[256];
  std::snprintf(geom, sizeof geom,
                "<geom name=\"pole\" type=\"capsule\" size=\"0.02\" fromto=\"%g %g %g %g %g %g\"/>",
                pole.a_W.x(), pole.a_W.y(), pole.a_W.z(), pole.b_W.x(), pole.b_W.y(), pole.b_W.z());
  xml.insert(xml.find("</worldbody>"), geom);
  sim::World world(scene::ComposedModel{xml, {}, {}});
  sim::ArmKinematics kin(world);
  Stpik closed(&kin, o);
  closed.SetObstacles({pole});
  const TrackResult c = Track(closed, world, path);
  EXPECT_TRUE(c.contacts.empty()) << c.reason;
  EXPECT_NE(c.status, TrackStatus::kContact);
  EXPECT_GT(c.min_obstacle_distance, o.obstacle_threshold - 0.002);
}

// A joint-space line: clear, it passes with one sample per control step at the given speed; with
// a pole where the hand passes half way, it is refused as a collision naming the pole.
TEST_F(ArmOnly, ChecksAJointLineForClearance) {
  const StpikOptions o;
  Stpik stpik(&kin_, o);
  ArmVector q1 = kin_.home();
  q1[0] += 0.8;  // swing the base joint
  const TrackResult clear = CheckJointLine(stpik, kin_.home(), q1, 0.4);
  EXPECT_TRUE(clear.ok()) << clear.reason;
  EXPECT_EQ(clear.q.size(), static_cast<size_t>(std::ceil(0.8 / 0.4 * o.rate)) + 1);
  EXPECT_NEAR((clear.q.back() - q1).norm(), 0.0, 1e-12);
  // the tool centre half way along the swing, inside a pole
  kin_.SetQ(kin_.home() + 0.5 * (q1 - kin_.home()));
  const Eigen::Vector3d mid = kin_.ToolPosition();
  sim::ObstacleShape pole;
  pole.kind = sim::ObstacleShape::Kind::kCapsule;
  pole.name = "pole";
  pole.radius = 0.02;
  pole.a_W = mid - Eigen::Vector3d(0, 0, 0.05);
  pole.b_W = mid + Eigen::Vector3d(0, 0, 0.05);
  stpik.SetObstacles({pole});
  const TrackResult hit = CheckJointLine(stpik, kin_.home(), q1, 0.4);
  EXPECT_EQ(hit.status, TrackStatus::kCollision);
  EXPECT_NE(hit.reason.find("pole"), std::string::npos) << hit.reason;
  EXPECT_LT(hit.time, 0.8 / 0.4);  // stopped on the way
  EXPECT_LT(Clearance(kin_, hit.q.back(), pole), o.obstacle_minimum);
}

TEST_F(ArmOnly, TracksAThirtyCentimetreLineInClosedLoop) {
  Stpik stpik(&kin_, StpikOptions{});
  world_.ResetHome();
  kin_.SetQ(kin_.home());
  const Eigen::Vector3d p0 = kin_.ToolPosition();
  const Eigen::Matrix3d R0 = kin_.ToolRotation();
  const CartesianPath line = CartesianPath::Line(p0, R0, p0 + Eigen::Vector3d(0.0, -0.3, 0.0), R0);
  const TrackResult r = Track(stpik, world_, line);
  EXPECT_TRUE(r.ok()) << r.reason;
  std::printf("30 cm line: max error %.2f mm over %.2f s\n", r.max_position_error * 1e3, r.time);
  EXPECT_LT(r.max_position_error, 0.01);
  EXPECT_TRUE(r.contacts.empty());
  // the hand really moved 30 cm in the simulation
  kin_.SetQ(Eigen::Map<const ArmVector>(world_.ArmQ().data()));
  EXPECT_NEAR((kin_.ToolPosition() - p0).norm(), 0.3, 0.005);
}

TEST_F(ArmOnly, ClosedLoopIsDeterministic) {
  Stpik stpik(&kin_, StpikOptions{});
  std::vector<std::vector<ArmVector>> runs;
  for (int i = 0; i < 2; ++i) {
    world_.ResetHome();
    kin_.SetQ(kin_.home());
    const Eigen::Vector3d p0 = kin_.ToolPosition();
    const Eigen::Matrix3d R0 = kin_.ToolRotation();
    runs.push_back(Track(stpik, world_, CartesianPath::Line(p0, R0, p0 + Eigen::Vector3d(0.1, 0.1, 0), R0)).q);
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (size_t i = 0; i < runs[0].size(); ++i) ASSERT_EQ(runs[0][i], runs[1][i]) << i;
}

TEST(StpikOptions, ReadsAndValidatesYaml) {
  const YAML::Node good = YAML::Load("k_position: 5\nobstacle_threshold: 0.05\n");
  const StpikOptions o = StpikOptions::FromYaml(good, "opts.yaml");
  EXPECT_DOUBLE_EQ(o.k_position, 5.0);
  EXPECT_DOUBLE_EQ(o.obstacle_threshold, 0.05);
  EXPECT_THROW(StpikOptions::FromYaml(YAML::Load("k_positon: 5\n"), "opts.yaml"), InputError);
  EXPECT_THROW(StpikOptions::FromYaml(YAML::Load("k_set: 900\n"), "opts.yaml"), InputError);
  EXPECT_THROW(StpikOptions::FromYaml(YAML::Load("obstacle_minimum: 0.5\n"), "opts.yaml"),
               InputError);
}

TEST(DampedPinv, IsExactAwayFromSingularitiesAndBoundedNearThem) {
  Eigen::MatrixXd a(2, 3);
  a << 1, 0, 0, 0, 2, 0;
  const Eigen::MatrixXd p = DampedPinv(a, 0.01, 0.05);
  EXPECT_TRUE((a * p).isApprox(Eigen::MatrixXd::Identity(2, 2), 1e-12));
  a(1, 1) = 1e-6;  // nearly singular
  const Eigen::MatrixXd q = DampedPinv(a, 0.01, 0.05);
  EXPECT_LT(q.norm(), 1.0 / 0.05);
}

namespace six {

// The Panda with joint 7 welded at its home angle (link 7's frame turned by it): a 6-joint arm
// written into `dir` as an MJCF and its description.
std::shared_ptr<const scene::ArmDescription> SixJointPanda(const std::string& dir) {
  std::string xml = qtree::testing::ReadText(qtree::testing::DataPath("mjcf/panda.xml"));
  auto cut = [&](const std::string& from, const std::string& to) {
    const size_t at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) xml.replace(at, from.size(), to);
  };
  const double q7 = 1.2093, a = std::sqrt(0.5), c = std::cos(q7 / 2), s = std::sin(q7 / 2);
  char quat[160];
  std::snprintf(quat, sizeof quat, "quat=\"%.12f %.12f %.12f %.12f\"", a * c, a * c, -a * s, a * s);  // Rx(pi/2) Rz(q7)
  cut("<body name=\"panda_link7\" pos=\"0.088 0 0\" quat=\"0.70710678118655 0.70710678118655 0 0\"",
      std::string("<body name=\"panda_link7\" pos=\"0.088 0 0\" ") + quat);
  cut("<joint name=\"panda_joint7\" class=\"wrist\" range=\"-2.8973 2.8973\"/>", "");
  const size_t act = xml.find("<position name=\"panda_act_joint7\"");
  if (act != std::string::npos) xml.erase(act, xml.find("/>", act) + 2 - act);
  cut("1.3228 1.2093 0 0\"", "1.3228 0 0\"");
  cut("1.3228 1.2093 0\"", "1.3228 0\"");
  qtree::testing::WriteFile(dir + "/panda6.xml", xml);
  std::string d = qtree::testing::ReadText(qtree::testing::DataPath("mjcf/panda.yaml"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"mjcf: panda.xml", "mjcf: panda6.xml"},
           {", panda_joint7]", "]"},
           {", panda_act_joint7]", "]"},
           {", panda_link7]", "]"},
           {"2.61, 2.61, 2.61]", "2.61, 2.61]"}}) {
    const size_t at = d.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) d.replace(at, from.size(), to);
  }
  return scene::LoadArmDescriptionShared(qtree::testing::WriteFile(dir + "/panda6.yaml", d));
}

// A 6-joint arm through the STPIK: its joint vector's 7th entry is the joint that is not there,
// its Jacobian column zero; a checked line and the same line in closed loop on the simulated arm
// reach their end with that entry 0 throughout and the 6 joints in range.
TEST(SixJointArm, TheStpikSolvesWithSixJointsAndTheSeventhNeverMoves) {
  const auto arm = SixJointPanda(qtree::testing::TempDir("six_joint"));
  ASSERT_EQ(arm->joints.size(), 6u);
  sim::World world(scene::ComposedModel{qtree::testing::ReadText(arm->mjcf), {}, {}, arm});
  sim::ArmKinematics kin(world);
  ASSERT_EQ(kin.dof(), 6);
  ASSERT_EQ(world.ArmQ().size(), 6u);
  kin.SetQ(kin.home());
  EXPECT_EQ(kin.ToolJacobian().col(6).norm(), 0.0);
  EXPECT_GT(kin.ToolJacobian().leftCols(6).norm(), 0.1);
  const Eigen::Vector3d p0 = kin.ToolPosition();
  const Eigen::Matrix3d R0 = kin.ToolRotation();
  const CartesianPath line = CartesianPath::Line(p0, R0, p0 + Eigen::Vector3d(0.0, 0.0, 0.05), R0);
  Stpik check(&kin, StpikOptions{});
  const TrackResult checked = Check(check, kin.home(), line);
  EXPECT_EQ(checked.status, TrackStatus::kOk) << checked.reason;
  world.ResetHome();
  StpikOptions loop_options;
  loop_options.path_position_tolerance = 0.03;  // along paths, as the motion layer runs physics
  loop_options.path_orientation_tolerance = 10.0;
  Stpik loop(&kin, loop_options);
  const TrackResult followed = Track(loop, world, line, {}, true);
  EXPECT_EQ(followed.status, TrackStatus::kOk) << followed.reason;
  std::printf("6-joint arm, 5 cm up: checked %.2f mm, followed in physics %.2f mm at most off the line\n",
              checked.max_position_error * 1e3, followed.max_position_error * 1e3);
  for (const TrackResult* r : {&checked, &followed}) {
    ASSERT_FALSE(r->q.empty());
    for (const ArmVector& q : r->q) {
      EXPECT_EQ(q[6], 0.0);
      for (int k = 0; k < 6; ++k) {
        EXPECT_GE(q[k], kin.limits().lo[k]);
        EXPECT_LE(q[k], kin.limits().hi[k]);
      }
    }
  }
  kin.SetQ(sim::ToArmVector(world.ArmQ()));
  EXPECT_LT((kin.ToolPosition() - (p0 + Eigen::Vector3d(0.0, 0.0, 0.05))).norm(), 0.002);  // the simulated arm got there
}

}  // namespace six

}  // namespace
}  // namespace qtree::control
