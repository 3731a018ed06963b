// Tests for check_memo.
#include "control/check_memo.h"

#include <gtest/gtest.h>

#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::control {
namespace {

using sim::ArmVector;

sim::ObstacleShape Pole(const std::string& name, const Eigen::Vector3d& at) {
  sim::ObstacleShape pole;
  pole.kind = sim::ObstacleShape::Kind::kCapsule;
  pole.name = name;
  pole.radius = 0.02;
  pole.a_W = at - Eigen::Vector3d(0, 0, 0.05);
  pole.b_W = at + Eigen::Vector3d(0, 0, 0.05);
  return pole;
}

// Every field of two results, the configurations compared at the last one (the memo keeps it).
void ExpectSame(const TrackResult& a, const TrackResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.max_position_error, b.max_position_error);
  EXPECT_EQ(a.max_orientation_error, b.max_orientation_error);
  EXPECT_EQ(a.final_position_error, b.final_position_error);
  EXPECT_EQ(a.final_orientation_error, b.final_orientation_error);
  EXPECT_EQ(a.min_obstacle_distance, b.min_obstacle_distance);
  EXPECT_EQ(a.min_self_distance, b.min_self_distance);
  EXPECT_EQ(a.held_by, b.held_by);
  ASSERT_FALSE(a.q.empty());
  ASSERT_FALSE(b.q.empty());
  EXPECT_EQ(a.q.back(), b.q.back());
}

// The arm alone at home, a 30 cm line of the tool, and a pole that the forearm meets on it.
class Memo : public ::testing::Test {
 protected:
  Memo() : world_(scene::ComposedModel{qtree::testing::ReadText(scene::ArmModelPath()), {}, {}}), kin_(world_), stpik_(&kin_, StpikOptions{}) {
    kin_.SetQ(kin_.home());
    p0_ = kin_.ToolPosition();
    R0_ = kin_.ToolRotation();
    path_ = CartesianPath::Line(p0_, R0_, p0_ + Eigen::Vector3d(0.0, 0.3, -0.1), R0_);
    // the tool's end point is inside this pole: the check is held off it
    in_the_way_ = Pole("in_the_way", p0_ + Eigen::Vector3d(0.0, 0.3, -0.1));
  }
  TrackResult Fresh(const std::vector<sim::ObstacleShape>& obstacles) {
    Stpik plain(&kin_, StpikOptions{});
    plain.SetObstacles(obstacles);
    return Check(plain, kin_.home(), path_);
  }
  sim::World world_;
  sim::ArmKinematics kin_;
  Stpik stpik_;
  Eigen::Vector3d p0_;
  Eigen::Matrix3d R0_;
  CartesianPath path_;
  sim::ObstacleShape in_the_way_;
};

// An object that moves where the arm never comes near leaves the check as it was: the memo
// answers it, bit for bit what a new check gives. Moved into the arm's way, it is checked anew.
TEST_F(Memo, AnObjectMovedFarFromTheArmGivesTheStoredCheckAndOneMovedNearANewOne) {
  CheckMemo memo(64 << 20);
  const std::vector<sim::ObstacleShape> before = {in_the_way_, Pole("far", Eigen::Vector3d(1.6, 1.6, 0.3))};
  stpik_.SetObstacles(before);
  const TrackResult first = memo.Check(stpik_, kin_.home(), path_);
  EXPECT_FALSE(first.ok());  // held off the pole
  EXPECT_EQ(memo.hits(), 0);
  EXPECT_EQ(memo.misses(), 1);

  const std::vector<sim::ObstacleShape> moved_far = {in_the_way_, Pole("far", Eigen::Vector3d(1.6, -1.6, 0.3))};
  stpik_.SetObstacles(moved_far);
  const TrackResult again = memo.Check(stpik_, kin_.home(), path_);
  EXPECT_EQ(memo.hits(), 1);
  ExpectSame(again, Fresh(moved_far));
  ASSERT_EQ(again.q.size(), 1u);  // the stored result keeps the last configuration only

  // the same object set down where the tool passes half way: a new check, another outcome
  const std::vector<sim::ObstacleShape> moved_near = {in_the_way_,
                                                      Pole("far", p0_ + Eigen::Vector3d(0.0, 0.15, -0.05))};
  stpik_.SetObstacles(moved_near);
  const TrackResult near = memo.Check(stpik_, kin_.home(), path_);
  EXPECT_EQ(memo.hits(), 1);
  EXPECT_EQ(memo.misses(), 2);
  const TrackResult fresh_near = Fresh(moved_near);
  ExpectSame(near, fresh_near);
  EXPECT_EQ(near.q.size(), fresh_near.q.size());
  EXPECT_NE(near.time, first.time);
  // another start is another check
  ArmVector q0 = kin_.home();
  q0[6] += 0.01;
  stpik_.SetObstacles(moved_far);
  memo.Check(stpik_, q0, path_);
  EXPECT_EQ(memo.hits(), 1);
}

// With nothing near the arm, the smallest clearance reported is a far object's: moving that
// object changes the result, so the memo checks again.
TEST_F(Memo, TheObjectOfTheReportedClearanceIsNeverTakenAsFar) {
  CheckMemo memo(64 << 20);
  stpik_.SetObstacles({Pole("far", Eigen::Vector3d(1.6, 1.6, 0.3))});
  const TrackResult first = memo.Check(stpik_, kin_.home(), path_);
  ASSERT_TRUE(first.ok()) << first.reason;
  const std::vector<sim::ObstacleShape> farther = {Pole("far", Eigen::Vector3d(1.7, 1.6, 0.3))};
  stpik_.SetObstacles(farther);
  const TrackResult second = memo.Check(stpik_, kin_.home(), path_);
  EXPECT_EQ(memo.hits(), 0);
  ExpectSame(second, Fresh(farther));
  EXPECT_GT(second.min_obstacle_distance, first.min_obstacle_distance);
}

// A budget of nothing keeps nothing.
TEST_F(Memo, ABudgetOfNothingKeepsNothing) {
  CheckMemo none(1);
  stpik_.SetObstacles({in_the_way_});
  for (int i = 0; i < 2; ++i) EXPECT_FALSE(none.Check(stpik_, kin_.home(), path_).ok());
  EXPECT_EQ(none.hits(), 0);
  EXPECT_EQ(none.misses(), 2);
  EXPECT_EQ(none.bytes(), 0u);
}

// A joint-space line is remembered the same way.
TEST_F(Memo, AJointLineIsRememberedWithItsObstacles) {
  CheckMemo memo(64 << 20);
  ArmVector q1 = kin_.home();
  q1[0] += 0.8;
  kin_.SetQ(kin_.home() + 0.5 * (q1 - kin_.home()));
  const sim::ObstacleShape hit = Pole("hit", kin_.ToolPosition());
  stpik_.SetObstacles({hit, Pole("far", Eigen::Vector3d(-1.6, 1.6, 0.3))});
  const TrackResult first = memo.CheckJointLine(stpik_, kin_.home(), q1, 0.4);
  EXPECT_EQ(first.status, TrackStatus::kCollision);
  stpik_.SetObstacles({hit, Pole("far", Eigen::Vector3d(-1.6, 1.2, 0.3))});
  const TrackResult second = memo.CheckJointLine(stpik_, kin_.home(), q1, 0.4);
  EXPECT_EQ(memo.hits(), 1);
  Stpik plain(&kin_, StpikOptions{});
  plain.SetObstacles({hit, Pole("far", Eigen::Vector3d(-1.6, 1.2, 0.3))});
  ExpectSame(second, CheckJointLine(plain, kin_.home(), q1, 0.4));
  // a different speed is a different line
  memo.CheckJointLine(stpik_, kin_.home(), q1, 0.5);
  EXPECT_EQ(memo.hits(), 1);
}

// The swept boxes bound the capsules: no step of the check comes closer to a point than the
// lower bound says.
TEST_F(Memo, TheSweptVolumeBoundsEveryStep) {
  SweptVolume swept;
  stpik_.SetObstacles({});
  const TrackResult r = Check(stpik_, kin_.home(), path_, &swept);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(swept.capsules, static_cast<int>(kin_.capsules().size()));
  EXPECT_EQ(swept.boxes.size(), ((r.q.size() - 1) / SweptVolume::kWindow + 1) * kin_.capsules().size());
  for (const Eigen::Vector3d& point : {Eigen::Vector3d(0.3, 0.4, 0.2), Eigen::Vector3d(-0.5, 0.1, 0.6)}) {
    const double bound = swept.LowerDistance(point, 0.0);
    double closest = 1e9;
    for (const ArmVector& q : r.q) {
      kin_.SetQ(q);
      for (const sim::ArmCapsule& c : kin_.capsules()) {
        Eigen::Vector3d a, b;
        kin_.CapsuleWorld(c, &a, &b);
        closest = std::min(closest, (0.5 * (a + b) - point).norm() - 0.5 * (b - a).norm() - c.radius);
      }
    }
    EXPECT_LE(bound, closest);
    EXPECT_GT(bound, closest - 0.15);  // and not uselessly loose: a window's sweep
  }
}

}  // namespace
}  // namespace qtree::control
