// Tests for relocator.
#include "motion/relocator.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <set>

#include "motion/grasp.h"
#include "motion/workspace_scene.h"
#include "sim/width_profile.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::motion {
namespace {

using qtree::testing::DataPath;

class FreeTest : public ::testing::Test {
 protected:
  FreeTest() : scene_(scene::LoadScene(DataPath("scenes/free_test.yaml"))) {}
  scene::SceneSpec scene_;
};

TEST_F(FreeTest, AFreeObstacleIsRelocatedInPhysics) {
  sim::World world(scene_);
  const auto start = ObjectPositions(world, scene_);
  Relocator relocator(scene_, RelocationOptions{});
  const std::array<double, 2> slot = scene_.zone.slots[0];
  const Relocation r = relocator.Relocate(world, "B", slot);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  EXPECT_EQ(r.status, RelocationStatus::kFeasible);
  EXPECT_TRUE(r.status == RelocationStatus::kFeasible);
  EXPECT_GT(r.trajectory.size(), 1000u);
  EXPECT_GT(r.timing.physics, 0.0);
  // B stands upright in its slot; nothing else moved; the arm is back at home
  const int b = world.BodyId("B");
  const auto p = world.BodyPosition(b);
  EXPECT_LT(std::hypot(p[0] - slot[0], p[1] - slot[1]), 0.02);
  EXPECT_LT(world.BodyTilt(b) * 180.0 / M_PI, 10.0);
  for (const char* other : {"A", "target"}) {
    const auto q = world.BodyPosition(world.BodyId(other));
    const auto& q0 = start.at(other);
    EXPECT_LT(std::hypot(q[0] - q0[0], q[1] - q0[1], q[2] - q0[2]), 0.005) << other;
  }
  const sim::ArmKinematics kin(world);
  const std::vector<double> q = world.ArmQ();
  for (int k = 0; k < sim::kArmDof; ++k) EXPECT_NEAR(q[k], kin.home()[k], 0.02) << k;
  // every executed configuration inside the joint ranges
  for (const sim::ArmVector& qs : r.trajectory) {
    for (int k = 0; k < sim::kArmDof; ++k) {
      ASSERT_GE(qs[k], kin.limits().lo[k]);
      ASSERT_LE(qs[k], kin.limits().hi[k]);
    }
  }
}

// By default nothing but the fingers' contacts holds the object: the composed model has no
// weld, and the object moves less than 5 mm and turns less than 3 deg in the hand from the
// moment the fingers closed to the moment they opened.
TEST_F(FreeTest, AFrictionGraspHoldsTheObjectThroughTheCarry) {
  sim::World world(scene_);
  const int noslip = world.model()->opt.noslip_iterations;
  ASSERT_GT(noslip, 0);  // the grip needs MuJoCo's no-slip pass
  int welds = 0;
  for (int e = 0; e < world.model()->neq; ++e) welds += world.model()->eq_type[e] == mjEQ_WELD;
  EXPECT_EQ(welds, 0);
  EXPECT_FALSE(world.HasWeld("B"));
  Relocator relocator(scene_, RelocationOptions{});
  const Relocation r = relocator.Relocate(world, "B", scene_.zone.slots[0]);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  ASSERT_TRUE(r.grip.measured);
  EXPECT_FALSE(r.grip.weld);
  EXPECT_GT(r.grip.slip, 0.0);  // measured, not assumed
  EXPECT_LT(r.grip.slip, 0.005);
  EXPECT_LT(r.grip.tilt_deg, 3.0);
  EXPECT_LT(r.grip.placed_tilt_deg, 3.0);
  EXPECT_NEAR(r.grip.placed_tilt_deg, world.BodyTilt(world.BodyId("B")) * 180.0 / M_PI, 0.5);
  // the move ran it only while holding; the world has it back as its model says
  EXPECT_EQ(world.model()->opt.noslip_iterations, noslip);
  // the same move judged with a tighter hold is refused as a slip: the check can fail
  sim::World again(scene_);
  RelocationOptions strict;
  strict.max_slip = 0.2 * r.grip.slip;
  strict.physics_attempts = 1;
  const Relocation tight = Relocator(scene_, strict).Relocate(again, "B", scene_.zone.slots[0]);
  EXPECT_FALSE(tight.feasible);
  EXPECT_EQ(tight.status, RelocationStatus::kGraspSlipped) << tight.detail;
}

// A weld only when the scene asks for it (physics.grasp: weld), and the answer says so.
TEST_F(FreeTest, AWeldHoldsOnlyWhenTheSceneAsksForIt) {
  scene::SceneSpec welded = scene_;
  welded.physics.weld_grasp = true;
  sim::World world(welded);
  EXPECT_TRUE(world.HasWeld("B"));
  const Relocation r = Relocator(welded, RelocationOptions{}).Relocate(world, "B", welded.zone.slots[0]);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  EXPECT_TRUE(r.grip.weld);
  EXPECT_LT(r.grip.slip, 0.005);
}

// Beyond the old 0.62-0.80 m band and far to either side: the arm turns about its base to
// face the object (joint 1, in joint space), and the grasp holds by friction to the slot.
TEST(Workspace, ALeftAndARightGraspBeyondTheOldBand) {
  for (const double bearing : {2.0944, -2.0944}) {  // +-120 deg
    const scene::SceneSpec s = qtree::testing::WorkspaceCell(0.85, bearing);
    sim::World world(s);
    const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "C", FreeDestinations(world, s, "C"));
    ASSERT_TRUE(r.feasible) << bearing << ": " << StatusName(r.status) << ": " << r.detail;
    EXPECT_FALSE(r.grip.weld);
    EXPECT_LT(r.grip.slip, 0.005);
    EXPECT_LT(r.grip.tilt_deg, 3.0);
    const auto p = world.BodyPosition(world.BodyId("C"));
    EXPECT_LT(std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), 0.02);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 0.85, 0.03);  // a slot 60 deg away on the same ring
    EXPECT_LT(world.BodyTilt(world.BodyId("C")) * 180.0 / M_PI, 3.0);
    // the tool went round: some executed configuration has joint 1 more than 90 deg from home's
    const sim::ArmKinematics kin(world);
    double turned = 0.0;
    for (const sim::ArmVector& q : r.trajectory) turned = std::max(turned, std::abs(q[0] - kin.home()[0]));
    EXPECT_GT(turned, M_PI / 2.0) << bearing;
    const std::vector<double> q = world.ArmQ();
    EXPECT_NEAR(q[0], kin.home()[0], 0.02);  // and came back home
  }
}

// Inside the old band, near the base: the set-down there is made with the hand turned off the
// place's bearing; straight in (no turn) the elbow or the wrist meets its limit.
TEST(Workspace, ANearGraspSetsDownWithTheHandTurned) {
  for (const double bearing : {1.0472, -1.0472}) {  // +-60 deg
    const scene::SceneSpec s = qtree::testing::WorkspaceCell(0.55, bearing);
    sim::World world(s);
    const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "C", FreeDestinations(world, s, "C"));
    ASSERT_TRUE(r.feasible) << bearing << ": " << StatusName(r.status) << ": " << r.detail;
    EXPECT_FALSE(r.grip.weld);
    EXPECT_LT(r.grip.slip, 0.005);
    const auto p = world.BodyPosition(world.BodyId("C"));
    EXPECT_LT(std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), 0.02);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 0.55, 0.03);
    EXPECT_LT(world.BodyTilt(world.BodyId("C")) * 180.0 / M_PI, 3.0);
    RelocationOptions straight;
    straight.physics = false;
    straight.near_place_turn = 0.0;
    sim::World again(s);
    const Relocation in = Relocator(s, straight).Relocate(again, "C", FreeDestinations(again, s, "C"));
    EXPECT_FALSE(in.feasible) << bearing;
    EXPECT_EQ(in.refused_at, Stage::kCheck) << in.detail;
  }
}

// A place 115 deg round the base from the object: the straight carry passes close to the base,
// where the arm folds onto itself, and is refused; round the base on an arc, above a taller
// object standing under the way, the move is held, placed upright and touches nothing else.
TEST(Workspace, AFarTurnIsCarriedRoundTheBase) {
  scene::SceneSpec s = qtree::testing::WorkspaceCell(0.72, 0.0);
  s.zone.slots = {{0.74 * std::cos(2.0), 0.74 * std::sin(2.0)}};
  scene::ObjectSpec tall = qtree::testing::WorkspaceCylinder("N", 0.2, 0.72);
  tall.height = 0.2;
  s.obstacles.push_back(tall);
  RelocationOptions straight;
  straight.physics = false;
  straight.arc_carry_beyond = 10.0;  // never round
  sim::World plain(s);
  const Relocation refused = Relocator(s, straight).Relocate(plain, "C", FreeDestinations(plain, s, "C"));
  EXPECT_FALSE(refused.feasible);
  sim::World world(s);
  const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "C", FreeDestinations(world, s, "C"));
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  EXPECT_FALSE(r.grip.weld);
  EXPECT_LT(r.grip.slip, 0.005);
  const auto p = world.BodyPosition(world.BodyId("C"));
  EXPECT_LT(std::hypot(p[0] - s.zone.slots[0][0], p[1] - s.zone.slots[0][1]), 0.02);
  EXPECT_LT(world.BodyTilt(world.BodyId("C")) * 180.0 / M_PI, 3.0);
  const auto n = world.BodyPosition(world.BodyId("N"));
  EXPECT_LT(std::hypot(n[0] - 0.2, n[1] - 0.72), 0.002);  // the object under the way stood still
}

TEST_F(FreeTest, TheOccludedTargetBecomesFeasibleOnceItsBlockerIsMoved) {
  sim::World world(scene_);
  Relocator relocator(scene_, RelocationOptions{});
  const Relocation blocked = relocator.Relocate(world, "target", scene_.target_place);
  EXPECT_FALSE(blocked.feasible);
  EXPECT_EQ(blocked.status, RelocationStatus::kOccluded);
  ASSERT_FALSE(blocked.blockers.empty());
  // B alone is one of the alternatives
  bool has_b = false;
  for (const auto& set : blocked.blockers) has_b = has_b || set == std::vector<std::string>{"B"};
  EXPECT_TRUE(has_b);
  ASSERT_TRUE(relocator.Relocate(world, "B", scene_.zone.slots[0]).feasible);
  const Relocation after = relocator.Relocate(world, "target", scene_.target_place);
  EXPECT_TRUE(after.feasible) << StatusName(after.status) << ": " << after.detail;
  const auto p = world.BodyPosition(world.BodyId("target"));
  EXPECT_LT(std::hypot(p[0] - scene_.target_place[0], p[1] - scene_.target_place[1]), 0.02);
}

// The same scene with B, in front of the target, made a fixture: it is never relocated, and
// no blocker set names it (an approach it is in the way of stays closed).
TEST(Fixtures, AFixtureIsNeverRelocatedNorNamedAsABlocker) {
  std::string text = qtree::testing::ReadFile(DataPath("scenes/free_test.yaml"));
  const std::string b = "  - {name: B, shape: box, size: [0.05, 0.05, 0.15], position: [0.67, 0.0], mass: 0.3}\n";
  const size_t at = text.find(b);
  ASSERT_NE(at, std::string::npos);
  text.erase(at, b.size());
  text.replace(text.find("relocation_zone:"), 16, "fixtures:\n" + b + "relocation_zone:");
  const scene::SceneSpec fixed = scene::LoadScene(qtree::testing::WriteFile(
      qtree::testing::TempDir("fixture") + "/free_test.yaml", text));
  ASSERT_EQ(fixed.obstacles.size(), 1u);
  ASSERT_EQ(fixed.fixtures.size(), 1u);
  const scene::SceneSpec movable = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  RelocationOptions planning;
  planning.physics = false;
  // with B an obstacle, moving B alone opens an approach to the target
  {
    sim::World world(movable);
    const Relocation r = Relocator(movable, planning).Relocate(world, "target", movable.target_place);
    ASSERT_FALSE(r.feasible);
    EXPECT_NE(std::find(r.blockers.begin(), r.blockers.end(), std::vector<std::string>{"B"}), r.blockers.end());
  }
  sim::World world(fixed);
  const auto start = ObjectPositions(world, fixed);
  Relocator relocator(fixed, planning);
  const Relocation r = relocator.Relocate(world, "target", fixed.target_place);
  for (const auto& set : r.blockers) EXPECT_EQ(std::count(set.begin(), set.end(), "B"), 0);
  const Relocation take_b = relocator.Relocate(world, "B", fixed.zone.slots[0]);
  EXPECT_FALSE(take_b.feasible);
  EXPECT_EQ(take_b.status, RelocationStatus::kUnknownObject);
  EXPECT_NE(take_b.detail.find("fixture"), std::string::npos) << take_b.detail;
  // in physics, B is a body like any other (it could be pushed), and it stood still
  EXPECT_GE(world.model()->body_jntadr[world.BodyId("B")], 0);
  const auto p = world.BodyPosition(world.BodyId("B"));
  EXPECT_LT(std::hypot(p[0] - start.at("B")[0], p[1] - start.at("B")[1]), 1e-6);
}

TEST_F(FreeTest, BlockersAreSound) {
  // for each refused move, relocating one of its blocker sets makes it feasible or changes
  // the answer (planning and STPIK check only, to keep the test short)
  RelocationOptions options;
  options.physics = false;
  Relocator relocator(scene_, options);
  sim::World world(scene_);
  const sim::Snapshot start = world.Save();
  const Relocation refused = relocator.Relocate(world, "target", scene_.target_place);
  ASSERT_FALSE(refused.feasible);
  RelocationOptions physical;
  Relocator mover(scene_, physical);
  int checked = 0;
  for (const auto& set : refused.blockers) {
    world.Restore(start);
    bool moved_all = true;
    for (size_t i = 0; i < set.size(); ++i) {
      moved_all = moved_all && mover.Relocate(world, set[i], scene_.zone.slots[i]).feasible;
    }
    if (!moved_all) continue;  // a set that cannot be relocated itself says nothing
    const Relocation again = relocator.Relocate(world, "target", scene_.target_place);
    EXPECT_TRUE(again.feasible || again.status != refused.status || again.blockers != refused.blockers)
        << "relocating " << set.front() << " changed nothing";
    ++checked;
  }
  EXPECT_GT(checked, 0);  // at least one set was relocatable and tried
}

TEST_F(FreeTest, SameInputsGiveIdenticalAnswersAndTrajectories) {
  std::vector<Relocation> runs;
  for (int i = 0; i < 2; ++i) {
    sim::World world(scene_);
    runs.push_back(Relocator(scene_, RelocationOptions{}).Relocate(world, "B", scene_.zone.slots[0]));
  }
  EXPECT_EQ(runs[0].feasible, runs[1].feasible);
  EXPECT_EQ(runs[0].status, runs[1].status);
  ASSERT_EQ(runs[0].trajectory.size(), runs[1].trajectory.size());
  for (size_t i = 0; i < runs[0].trajectory.size(); ++i) {
    ASSERT_EQ(runs[0].trajectory[i], runs[1].trajectory[i]) << i;
  }
}

TEST_F(FreeTest, AKnockedOverNeighbourIsJudgedDisturbed) {
  // the verdict that ends every relocation: knock A over in the simulation, then judge
  sim::World world(scene_);
  const auto start = ObjectPositions(world, scene_);
  const int a = world.BodyId("A");
  // laid on its side, a little off its spot
  const int adr = world.model()->jnt_qposadr[world.model()->body_jntadr[a]];
  mjtNum* q = world.mutable_data()->qpos + adr;
  q[0] += 0.04;
  q[2] = scene_.table.height + 0.04;
  q[3] = std::sqrt(0.5), q[4] = std::sqrt(0.5), q[5] = 0.0, q[6] = 0.0;
  world.Step(500);
  ASSERT_GT(world.BodyTilt(a), 0.3);  // it really fell
  std::string detail;
  const RelocationStatus verdict = JudgeOutcome(world, "B", start, start.at("B")[2] + 0.1,
                                           {start.at("B")[0], start.at("B")[1]},
                                           RelocationOptions{}, &detail);
  EXPECT_EQ(verdict, RelocationStatus::kDisturbedOthers);
  EXPECT_STREQ(StatusName(verdict), "disturbed_others");
  EXPECT_NE(detail.find("A moved"), std::string::npos);
}

// The whole relocation, when planning is blind to a neighbour (as when perception misses it):
// B stands in the target's approach; the hand runs into it in physics, and the contacts refuse
// the move as disturbed_others, with the world restored.
TEST_F(FreeTest, ARelocationThatKnocksANeighbourIsRefusedAsDisturbed) {
  sim::World world(scene_);
  const auto start = ObjectPositions(world, scene_);
  RelocationOptions options;
  options.unperceived = {"B"};
  options.grasp.max_off_bearing = 0.0;  // the one approach straight through B
  options.physics_attempts = 1;
  const Relocation r = Relocator(scene_, options).Relocate(world, "target", scene_.target_place);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.status, RelocationStatus::kDisturbedOthers) << r.detail;
  EXPECT_NE(r.detail.find("B moved"), std::string::npos) << r.detail;
  EXPECT_GT(r.timing.physics, 0.0);  // decided by the simulation, not by planning
  EXPECT_EQ(ObjectPositions(world, scene_), start);
}

}  // namespace
}  // namespace qtree::motion

namespace qtree::motion {
namespace {

// The bundled scenarios' measured optima (`qtree scene analyze`, physics on).
struct Chain {
  const char* scene;
  std::vector<std::string> optimum;  // the obstacles, in order, before the target
};

void PrintTo(const Chain& c, std::ostream* os) { *os << c.scene; }

class ScenarioChain : public ::testing::TestWithParam<Chain> {};

// In physics, as the oracle does it (each obstacle to the first free slot that works): the
// target is occluded at the start and after every proper prefix of its optimal sequence, and
// feasible after the whole; every object ends upright where the answer says it was put.
TEST_P(ScenarioChain, TargetIsOccludedUntilItsOptimalSequenceIsRelocated) {
  const scene::SceneSpec s = scene::LoadScene(DataPath(std::string("scenes/") + GetParam().scene + ".yaml"));
  const std::string& target = s.target.name;
  sim::World world(s);
  const Relocator relocator(s, RelocationOptions{});
  const Relocation first = relocator.Relocate(world, target, FreeDestinations(world, s, target));
  EXPECT_FALSE(first.feasible);
  EXPECT_EQ(first.status, RelocationStatus::kOccluded);
  EXPECT_FALSE(first.blockers.empty());
  const std::vector<std::string>& optimum = GetParam().optimum;
  for (size_t k = 0; k < optimum.size(); ++k) {
    const Relocation r = relocator.Relocate(world, optimum[k], FreeDestinations(world, s, optimum[k]));
    ASSERT_TRUE(r.feasible) << optimum[k] << ": " << StatusName(r.status) << ": " << r.detail;
    const int body = world.BodyId(optimum[k]);
    const auto p = world.BodyPosition(body);
    EXPECT_LT(std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), 0.02) << optimum[k];
    EXPECT_LT(world.BodyTilt(body) * 180.0 / M_PI, 10.0) << optimum[k];
    if (k + 1 < optimum.size()) {
      const Relocation early = relocator.Relocate(world, target, s.target_place);
      EXPECT_FALSE(early.feasible) << "after " << k + 1 << " of the chain";
      EXPECT_EQ(early.status, RelocationStatus::kOccluded) << "after " << k + 1 << " of the chain";
    }
  }
  const Relocation last = relocator.Relocate(world, target, FreeDestinations(world, s, target));
  ASSERT_TRUE(last.feasible) << StatusName(last.status) << ": " << last.detail;
  const auto t = world.BodyPosition(world.BodyId(target));
  EXPECT_LT(std::hypot(t[0] - s.target_place[0], t[1] - s.target_place[1]), 0.02);
}

// The chain's verdicts do not depend on the step: each move of the optimum and then the target,
// run at the scene's physics (2 ms, nothing judged again) and at the reference fidelity (0.5 ms,
// the solver's tolerance 1e-10, twice the no-slip iterations), is held at both, with a slip
// under half its limit at both and within a tenth of the limit between them.
TEST_P(ScenarioChain, ItsVerdictsAreTheSameAtTheReferenceFidelity) {
  const scene::SceneSpec production = scene::LoadScene(DataPath(std::string("scenes/") + GetParam().scene + ".yaml"));
  scene::SceneSpec reference = production;
  reference.physics = production.physics.AtReference(0.0005);
  RelocationOptions o;
  o.adjudicate_band = 0.0;  // each fidelity answers alone
  std::vector<std::string> chain = GetParam().optimum;
  chain.push_back(production.target.name);
  std::vector<std::vector<Relocation>> runs;
  for (const scene::SceneSpec* s : std::vector<const scene::SceneSpec*>{&production, &reference}) {
    sim::World world(*s);
    const Relocator relocator(*s, o);
    std::vector<Relocation>& moves = runs.emplace_back();
    for (const std::string& object : chain) {
      const bool target = object == s->target.name;
      moves.push_back(relocator.Relocate(world, object,
                                         target ? std::vector<std::array<double, 2>>{s->target_place}
                                                : FreeDestinations(world, *s, object)));
      if (!moves.back().feasible) break;
    }
  }
  ASSERT_EQ(runs[0].size(), chain.size());
  ASSERT_EQ(runs[1].size(), chain.size());
  for (size_t k = 0; k < chain.size(); ++k) {
    for (const std::vector<Relocation>& moves : runs) {
      const Relocation& r = moves[k];
      EXPECT_TRUE(r.feasible) << chain[k] << ": " << StatusName(r.status) << ": " << r.detail;
      ASSERT_TRUE(r.margins.slip.measured) << chain[k];
      EXPECT_LT(r.margins.slip.value, 0.5 * r.margins.slip.limit) << chain[k];
    }
    EXPECT_LT(std::abs(runs[0][k].margins.slip.value - runs[1][k].margins.slip.value), 0.1 * runs[0][k].margins.slip.limit)
        << chain[k];
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, ScenarioChain,
                         ::testing::Values(Chain{"scenario1", {"O3", "O5", "O4"}},
                                           Chain{"scenario2", {"O9", "O7", "O5", "O1"}},
                                           Chain{"scenario3", {"O2", "O5", "O11", "O7", "O14"}},
                                           Chain{"kitchen", {"beans", "jam", "salt"}}),
                         [](const auto& info) { return std::string(info.param.scene); });

// With placement keep_ways the free slots that cross the way in to an object not yet moved
// come last (in their order), first_come keeps the scene's order, and a moved object's way
// no longer counts.
TEST(FreeDestinations, KeepWaysTriesTheSlotsThatCloseAWayLast) {
  scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  const std::array<double, 2> before_target = {0.50, 0.0};  // between the base and the target (0.78, 0)
  const std::array<double, 2> before_a = {0.449, 0.275};    // 20 cm from A (0.62, 0.38) toward the base
  const std::array<double, 2> clear = {0.0, 0.75};          // beside the base
  s.zone.slots = {before_target, before_a, clear};
  sim::World world(s);
  using Slots = std::vector<std::array<double, 2>>;
  EXPECT_EQ(FreeDestinations(world, s, "B"), (Slots{before_target, before_a, clear}));
  s.zone.keep_ways = true;
  EXPECT_EQ(FreeDestinations(world, s, "B"), (Slots{clear, before_target, before_a}));
  EXPECT_EQ(FreeDestinations(world, s, "B", {"A"}), (Slots{before_a, clear, before_target}));
  // for A: its own ways are not counted; before_a crosses one of B's (60 deg off its bearing)
  EXPECT_EQ(FreeDestinations(world, s, "A"), (Slots{clear, before_a, before_target}));
  // the target's carry to p_t,f (0.58, -0.42) is a way too: a slot on it, 4 cm short of the
  // place, crosses no approach; for the target itself its own carry does not count
  const std::array<double, 2> on_carry = {0.60, -0.38};
  EXPECT_EQ(WaysClosedAt(world, s, "B", {}, on_carry), 1);
  EXPECT_EQ(WaysClosedAt(world, s, "target", {}, on_carry), 0);
  EXPECT_EQ(WaysClosedAt(world, s, "B", {}, clear), 0);
  s.zone.slots = {on_carry, clear};
  EXPECT_EQ(FreeDestinations(world, s, "B"), (Slots{clear, on_carry}));
}

// Free slots: the target goes to p_t,f; a slot with an object on it is skipped; with every slot
// taken the move is refused as no_place and the world is left as it was.
TEST(FreeDestinations, SkipTakenSlotsAndRefuseWhenNoneIsLeft) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  sim::World world(s);
  ASSERT_GE(s.zone.slots.size(), 2u);
  const auto target = FreeDestinations(world, s, s.target.name);
  ASSERT_EQ(target.size(), 1u);
  EXPECT_EQ(target.front(), s.target_place);
  EXPECT_EQ(FreeDestinations(world, s, "B").size(), s.zone.slots.size());
  const double table = s.table.height;
  world.PlaceBody("A", {s.zone.slots[0][0], s.zone.slots[0][1], table + 0.5 * s.Find("A")->height});
  const auto left = FreeDestinations(world, s, "B");
  ASSERT_EQ(left.size(), s.zone.slots.size() - 1);
  EXPECT_EQ(left.front(), s.zone.slots[1]);
  RelocationOptions options;
  options.physics = false;
  const auto before = ObjectPositions(world, s);
  const Relocation none = Relocator(s, options).Relocate(world, "B", std::vector<std::array<double, 2>>{});
  EXPECT_FALSE(none.feasible);
  EXPECT_EQ(none.status, RelocationStatus::kNoPlace);
  EXPECT_EQ(none.status, RelocationStatus::kNoPlace);
  EXPECT_STREQ(StatusName(none.status), "no_place");  // the JSON name
  EXPECT_EQ(ObjectPositions(world, s), before);
}

}  // namespace
}  // namespace qtree::motion

namespace qtree::motion {
namespace {

// For each move refused at the start of a bundled scenario, relocating one of its blocker sets
// (where its objects are relocatable, as the oracle does it) makes it feasible or changes the
// answer, and the new answer never names a relocated object as a blocker. Planning and STPIK
// check only, to keep the test short.
class BlockerSoundness : public ::testing::TestWithParam<const char*> {};

TEST_P(BlockerSoundness, RelocatingABlockerSetChangesTheAnswer) {
  const scene::SceneSpec s = scene::LoadScene(DataPath(std::string("scenes/") + GetParam() + ".yaml"));
  RelocationOptions options;
  options.physics = false;
  const Relocator relocator(s, options);
  sim::World world(s);
  const sim::Snapshot start = world.Save();
  int checked = 0;
  for (const scene::ObjectSpec* o : s.Objects()) {
    world.Restore(start);
    const Relocation refused = relocator.Relocate(world, o->name, FreeDestinations(world, s, o->name));
    if (refused.feasible) continue;
    for (const auto& set : refused.blockers) {
      world.Restore(start);
      std::set<std::string> moved;
      for (size_t i = 0; i < set.size() && moved.size() == i; ++i) {
        if (relocator.Relocate(world, set[i], FreeDestinations(world, s, set[i]), moved).feasible) {
          moved.insert(set[i]);
        }
      }
      if (moved.size() != set.size()) continue;
      const Relocation again = relocator.Relocate(world, o->name, FreeDestinations(world, s, o->name), moved);
      EXPECT_TRUE(again.feasible || again.status != refused.status || again.blockers != refused.blockers)
          << o->name << " after relocating " << set.front();
      for (const auto& other : again.blockers) {
        for (const std::string& name : other) EXPECT_EQ(moved.count(name), 0u) << o->name << ": " << name;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Bundled, BlockerSoundness, ::testing::Values("scenario1", "scenario2", "scenario3"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
// A mesh beside the target is kept clear of by its shape: a bottle whose axis stands 11 cm from
// the target's (MuJoCo's bounding sphere of it, 10 cm, reaches into the target itself, so that
// bound refused every grasp) lets the target go, planned, checked and executed in physics, as
// a cylinder of the bottle's body would.
TEST(Relocator, AMeshBesideTheTargetIsPlannedAroundByItsShape) {
  const std::string text =
      "name: near\ntable: {size: [1.1, 1.8], center: [0.45, 0.0], height: 0.7}\nrobot: {base: [0.0, 0.0]}\n"
      "target: {name: can, shape: cylinder, radius: 0.03, height: 0.14, position: [0.74, 0.0], place: [0.55, -0.4], "
      "mass: 0.2}\nobstacles:\n  - {name: bottle, shape: mesh, mesh: " + DataPath("assets/bottle.obj") +
      ", position: [0.74, 0.11], mass: 0.3}\nrelocation_zone:\n  slots: [[0.45, 0.5], [0.35, 0.6]]\n";
  const scene::SceneSpec s = scene::LoadSceneText(text, "near.yaml", ".");
  sim::World world(s);
  const int g = mj_name2id(world.model(), mjOBJ_GEOM, "bottle");
  ASSERT_GE(g, 0);
  EXPECT_GT(world.model()->geom_rbound[g] + 0.03, 0.11);  // the sphere would touch the target
  const auto before = ObjectPositions(world, s);
  const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "can", {s.target_place});
  ASSERT_TRUE(r.feasible) << r.detail;
  EXPECT_TRUE(r.grip.measured);
  const auto after = ObjectPositions(world, s);
  EXPECT_LT(std::hypot(after.at("bottle")[0] - before.at("bottle")[0], after.at("bottle")[1] - before.at("bottle")[1]), 0.005);
  EXPECT_LT(std::hypot(after.at("can")[0] - s.target_place[0], after.at("can")[1] - s.target_place[1]), 0.02);
}

// A mesh close beside the target, on any side: its axis 8 cm (the bottle, its body 1.8 cm from
// the can) or 9 cm (the mug, its handle toward the can) from the can's, behind it, to the side
// or across. MuJoCo's bounding sphere of the mesh reaches into the can, so that bound refused
// every grasp; by its shape, and with the hand as far ahead of the tool centre as its fingers
// reach near an object, the can is planned, checked and executed in physics, held by friction,
// and the mesh is not moved.
struct NearMesh {
  const char* mesh;
  double distance, bearing_deg;  // of the mesh's axis from the can's, 0: straight behind it
};

void PrintTo(const NearMesh& n, std::ostream* os) { *os << n.mesh << " at " << n.distance << " m, " << n.bearing_deg << " deg"; }

class MeshBesideTheTarget : public ::testing::TestWithParam<NearMesh> {};

TEST_P(MeshBesideTheTarget, IsPlannedAroundByItsShape) {
  const NearMesh n = GetParam();
  const double a = n.bearing_deg * M_PI / 180.0;
  const double x = 0.74 + n.distance * std::cos(a), y = n.distance * std::sin(a);
  const std::string text =
      "name: near\ntable: {size: [1.1, 1.8], center: [0.45, 0.0], height: 0.7}\nrobot: {base: [0.0, 0.0]}\n"
      "target: {name: can, shape: cylinder, radius: 0.03, height: 0.14, position: [0.74, 0.0], place: [0.55, -0.4], "
      "mass: 0.2}\nobstacles:\n  - {name: near, shape: mesh, mesh: " + DataPath(std::string("assets/") + n.mesh) +
      ", position: [" + std::to_string(x) + ", " + std::to_string(y) + "], mass: 0.3}\n"
      "relocation_zone:\n  slots: [[0.45, 0.5], [0.35, 0.6]]\n";
  const scene::SceneSpec s = scene::LoadSceneText(text, "near.yaml", ".");
  sim::World world(s);
  const int g = mj_name2id(world.model(), mjOBJ_GEOM, "near");
  ASSERT_GE(g, 0);
  EXPECT_GT(world.model()->geom_rbound[g], n.distance - 0.03 + 0.01);  // the sphere reaches into the can
  const auto before = ObjectPositions(world, s);
  const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "can", {s.target_place});
  ASSERT_TRUE(r.feasible) << r.detail;
  ASSERT_TRUE(r.grip.measured);
  EXPECT_FALSE(r.grip.weld);
  const auto after = ObjectPositions(world, s);
  EXPECT_LT(std::hypot(after.at("near")[0] - before.at("near")[0], after.at("near")[1] - before.at("near")[1]), 0.005);
  EXPECT_LT(std::hypot(after.at("can")[0] - s.target_place[0], after.at("can")[1] - s.target_place[1]), 0.02);
}

INSTANTIATE_TEST_SUITE_P(Assets, MeshBesideTheTarget,
                         ::testing::Values(NearMesh{"bottle.obj", 0.08, 0.0}, NearMesh{"bottle.obj", 0.08, 60.0},
                                           NearMesh{"bottle.obj", 0.08, 90.0}, NearMesh{"mug_handle.obj", 0.09, 0.0}),
                         [](const auto& info) {
                           return std::string(info.param.mesh[0] == 'b' ? "bottle" : "mug") + "_at_" +
                                  std::to_string(static_cast<int>(info.param.bearing_deg)) + "_deg";
                         });

namespace {

// A table with a bottle (a wide body, a thin neck), a cylinder 14 cm across and a box.
scene::SceneSpec ShapesScene() {
  const std::string text =
      "name: shapes\ntable: {size: [1.1, 1.8], center: [0.45, 0.0], height: 0.7}\nrobot: {base: [0.0, 0.0]}\n"
      "target: {name: can, shape: cylinder, radius: 0.03, height: 0.14, position: [0.74, 0.0], place: [0.55, -0.4]}\n"
      "obstacles:\n  - {name: bottle, shape: mesh, mesh: " + qtree::testing::DataPath("assets/bottle.obj") +
      ", position: [0.70, 0.30], mass: 0.3}\n"
      "  - {name: drum, shape: cylinder, radius: 0.07, height: 0.15, position: [0.66, -0.32]}\n"
      "  - {name: brick, shape: box, size: [0.04, 0.08, 0.12], position: [0.85, 0.0]}\n"
      "relocation_zone:\n  slots: [[0.35, 0.6], [0.35, -0.62]]\n";
  return scene::LoadSceneText(text, "shapes.yaml", ".");
}

}  // namespace

// The width profile follows the shape: a bottle's neck is narrower than its body, a cylinder is
// its diameter all the way up, a box its side square-on and its diagonal at 45 degrees.
TEST(WidthProfile, FollowsTheShapeBandByBand) {
  const scene::SceneSpec s = ShapesScene();
  sim::World world(s);
  const std::vector<sim::WidthBand> bottle = sim::WidthProfile(world, "bottle", {0.0, 1.0});
  ASSERT_EQ(bottle.size(), 12u);
  EXPECT_NEAR(bottle[3].width, 0.064, 0.004);                   // the body: 3.2 cm radius
  EXPECT_LT(bottle.back().width, 0.6 * bottle[3].width);       // the neck (1.3 cm radius, a lip at the top)
  EXPECT_NEAR(bottle.front().z0, s.table.height, 0.005);        // standing on the table
  EXPECT_NEAR(bottle.back().z1 - bottle.front().z0, 0.20, 0.005);
  for (const sim::WidthBand& b : sim::WidthProfile(world, "drum", {1.0, 0.0})) EXPECT_NEAR(b.width, 0.14, 0.001);
  const double square = sim::WidthProfile(world, "brick", {1.0, 0.0})[5].width;
  const double diagonal = sim::WidthProfile(world, "brick", {std::sqrt(0.5), std::sqrt(0.5)})[5].width;
  EXPECT_NEAR(square, 0.04, 1e-6);
  EXPECT_NEAR(diagonal, std::sqrt(0.5) * (0.04 + 0.08), 1e-6);
  EXPECT_TRUE(sim::WidthProfile(world, "nobody", {1.0, 0.0}).empty());
}

namespace {

// A box standing alone in front of the arm (household packaging: low, deep and narrow).
scene::SceneSpec LoneBox(double sx, double sy, double sz, double yaw, std::array<double, 2> at = {0.68, 0.05},
                         double mass = 0.3) {
  const std::string text =
      "name: box\ntable: {size: [1.1, 1.7], center: [0.45, 0.0], height: 0.7}\nrobot: {base: [0.0, 0.0]}\n"
      "target: {name: target, shape: cylinder, radius: 0.03, height: 0.14, position: [0.6, -0.45], "
      "place: [0.5, -0.55], mass: 0.2}\nobstacles:\n  - {name: B, shape: box, size: [" + std::to_string(sx) + ", " +
      std::to_string(sy) + ", " + std::to_string(sz) + "], position: [" + std::to_string(at[0]) + ", " +
      std::to_string(at[1]) + "], yaw: " + std::to_string(yaw) +
      ", mass: " + std::to_string(mass) + "}\nrelocation_zone:\n  slots: [[0.46, 0.55], [0.36, 0.62]]\n";
  return scene::LoadSceneText(text, "box.yaml", ".");
}

}  // namespace

// Boxes lower than 9 cm and deeper than the standoff, as a pudding box (3.5 x 11 x 8.9 cm) and
// a potted-meat can (5 x 9.7 x 8.3 cm) stand: taken across a side that fits the hand, the
// fingers 2 cm below the top (the band of the default height reaches below min_height), the
// pre-grasp standing the open hand's reach off the box's near face (a 12 cm standoff put the hand
// into an 11 cm deep box), the lifted box's base, not its capsule's round end, kept off the table.
// Before, both were refused no_grasp_width at every yaw.
TEST(SideGrasps, ALowDeepBoxIsTakenAcrossASideThatFits) {
  const RelocationOptions defaults;
  for (const std::array<double, 3> size : {std::array<double, 3>{0.035, 0.11, 0.089}, {0.05, 0.097, 0.083}}) {
    for (const double yaw : {0.0, 0.8, 1.57}) {
      const scene::SceneSpec s = LoneBox(size[0], size[1], size[2], yaw);
      sim::World world(s);
      const double reach = PlannerHand(world).Front() + defaults.planner.clearance;
      const scene::ObjectSpec& box = *s.Find("B");
      const std::vector<GraspCandidate> grasps = SideGrasps(s, box, {0.68, 0.05}, defaults.grasp, &world, nullptr, reach);
      ASSERT_FALSE(grasps.empty()) << size[0] << " yaw " << yaw;
      for (const GraspCandidate& g : grasps) {
        EXPECT_NEAR(g.grasp_height, size[2] - 0.02, 1e-9);
        const double a = g.yaw - yaw;  // the approach in the box's frame
        EXPECT_LE(std::abs(std::sin(a)) * size[0] + std::abs(std::cos(a)) * size[1], defaults.grasp.max_width + 1e-6);
        const double near_face = 0.5 * (std::abs(std::cos(a)) * size[0] + std::abs(std::sin(a)) * size[1]);
        EXPECT_GE((g.grasp - g.pre_grasp).norm(), near_face + reach - 1e-9);
        EXPECT_GE((g.grasp - g.pre_grasp).norm(), defaults.grasp.standoff - 1e-9);
      }
      RelocationOptions planning_only;
      planning_only.physics = false;
      const Relocation r = Relocator(s, planning_only).Relocate(world, "B", s.zone.slots[0]);
      EXPECT_TRUE(r.feasible) << size[0] << " yaw " << yaw << ": " << StatusName(r.status) << " " << r.detail;
    }
  }
  // a box too low for the hand (5.5 cm) says so
  const scene::SceneSpec s = LoneBox(0.04, 0.08, 0.055, 0.0);
  sim::World world(s);
  RelocationOptions planning_only;
  planning_only.physics = false;
  const Relocation r = Relocator(s, planning_only).Relocate(world, "B", s.zone.slots[0]);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.status, RelocationStatus::kNoGrasp);
  EXPECT_NE(r.detail.find("too low for it"), std::string::npos) << r.detail;
}

// The potted-meat can in physics: held by friction within the grip limits, set down upright in
// its slot.
TEST(Relocator, ALowBoxIsRelocatedInPhysicsHeldByFriction) {
  const scene::SceneSpec s = LoneBox(0.05, 0.097, 0.083, 0.4);
  sim::World world(s);
  const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "B", s.zone.slots[0]);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  ASSERT_TRUE(r.grip.measured);
  EXPECT_FALSE(r.grip.weld);
  EXPECT_LE(r.grip.slip, RelocationOptions{}.max_slip);
  const std::array<double, 3> p = world.BodyPosition(world.BodyId("B"));
  EXPECT_LT(std::hypot(p[0] - s.zone.slots[0][0], p[1] - s.zone.slots[0][1]), 0.02);
  EXPECT_LT(world.BodyTilt(world.BodyId("B")) * 180.0 / M_PI, 3.0);
}

namespace {

// The heading's angle to the nearest multiple of 90 degrees from `yaw` (rad).
double OffSquare(double heading, double yaw) { return std::abs(std::remainder(heading - yaw, 0.5 * M_PI)); }

}  // namespace

// A finger may brush the object it has just let go on the way out: the mustard bottle's box
// (5.8 x 9.5 x 19 cm, its published 0.603 kg) at (0.68, 0.05) turned 1.2 rad stands against
// finger 1 once the fingers open, and the retreat slides past it. That contact failed the move
// ("retreat: the arm touched finger_1/B"); now where the box ends is what is judged: on its
// slot, upright, and nothing else touched.
TEST(Relocator, AFingerBrushingTheReleasedObjectOnTheWayOutIsJudgedByWhereItEnds) {
  const scene::SceneSpec s = LoneBox(0.058, 0.095, 0.19, 1.2, {0.68, 0.05}, 0.603);
  sim::World world(s);
  const auto start = ObjectPositions(world, s);
  const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "B", s.zone.slots);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  const std::array<double, 3> p = world.BodyPosition(world.BodyId("B"));
  EXPECT_LT(std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), RelocationOptions{}.place_tolerance);
  EXPECT_LT(world.BodyTilt(world.BodyId("B")) * 180.0 / M_PI, 3.0);
  const std::array<double, 3> t = world.BodyPosition(world.BodyId("target"));
  EXPECT_LT(std::hypot(t[0] - start.at("target")[0], t[1] - start.at("target")[1]), 0.005);
}

// Closed fingers hold where they stopped (hold_fingers): the pudding box at (0.6, -0.25) turned
// 1.2 rad, taken 12 degrees off its sides. With plain force-limited servos the two fingers on one
// side push it and the single finger back as they close, and it creeps in the hand during the
// carry: 2.3 mm at the pads' stiffness (7.5 mm, grasp_slipped, with the softer pads of before);
// held, 1.4 mm, within the grip limits, and it is set down upright.
TEST(Relocator, ClosedFingersHoldWhereTheyStopped) {
  const scene::SceneSpec s = LoneBox(0.035, 0.11, 0.089, 1.2, {0.6, -0.25});
  RelocationOptions plain;
  plain.hold_fingers = false;
  sim::World before(s);
  const Relocation pushed = Relocator(s, plain).Relocate(before, "B", s.zone.slots);
  ASSERT_TRUE(pushed.grip.measured) << StatusName(pushed.status) << ": " << pushed.detail;
  sim::World world(s);
  const RelocationOptions defaults;
  const Relocation r = Relocator(s, defaults).Relocate(world, "B", s.zone.slots);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  ASSERT_TRUE(r.grip.measured);
  EXPECT_FALSE(r.grip.weld);
  EXPECT_GT(pushed.grip.slip, r.grip.slip + 0.0005);  // the held fingers let it creep less
  EXPECT_LE(r.grip.slip, defaults.max_slip);
  EXPECT_LE(r.grip.tilt_deg, defaults.max_hand_tilt_deg);
  const std::array<double, 3> p = world.BodyPosition(world.BodyId("B"));
  EXPECT_LT(std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), 0.02);
  EXPECT_LT(world.BodyTilt(world.BodyId("B")) * 180.0 / M_PI, 3.0);
}

// The set-down moves by where the fingers left the object in the hand (place_by_grip): the
// pudding box square to the base (yaw 0), whose square headings the arm cannot take, is gripped
// 26 degrees off its sides and turned by the closing fingers off the tool centre. Set down where
// the plan put the tool, it ends 1.9 cm off its slot (2.1 cm, misplaced, with the softer pads of
// before); moved by its offset in the hand, it lands within 5 mm of its slot, upright.
TEST(Relocator, TheSetDownMovesByWhereTheObjectSitsInTheHand) {
  const scene::SceneSpec s = LoneBox(0.035, 0.11, 0.089, 0.0);
  RelocationOptions as_planned;
  as_planned.place_by_grip = false;
  sim::World before(s);
  const Relocation off = Relocator(s, as_planned).Relocate(before, "B", s.zone.slots);
  ASSERT_TRUE(off.margins.place_error.measured) << StatusName(off.status) << ": " << off.detail;
  EXPECT_GT(off.margins.place_error.value, 0.015);
  sim::World world(s);
  const RelocationOptions defaults;
  const Relocation r = Relocator(s, defaults).Relocate(world, "B", s.zone.slots);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  EXPECT_GT(OffSquare(r.approach_yaw, 0.0), 0.3);
  EXPECT_LE(r.grip.slip, defaults.max_slip);
  const std::array<double, 3> p = world.BodyPosition(world.BodyId("B"));
  EXPECT_LT(std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), 0.3 * off.margins.place_error.value);
  EXPECT_LT(world.BodyTilt(world.BodyId("B")) * 180.0 / M_PI, 3.0);
}

// Relocates `names` in turn with physics and the default options, each to its first free place:
// every move feasible, the object within the place tolerance of its destination and upright.
// Returns each move's relocation.
std::vector<Relocation> RelocateInTurnAndPlace(const scene::SceneSpec& s, const std::vector<std::string>& names,
                                               sim::World* world) {
  const RelocationOptions defaults;
  const Relocator relocator(s, defaults);
  std::vector<Relocation> out;
  for (const std::string& name : names) {
    const Relocation r = relocator.Relocate(*world, name, FreeDestinations(*world, s, name));
    EXPECT_TRUE(r.feasible) << name << ": " << StatusName(r.status) << ": " << r.detail;
    const std::array<double, 3> p = world->BodyPosition(world->BodyId(name));
    EXPECT_LT(std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), defaults.place_tolerance) << name;
    EXPECT_LT(world->BodyTilt(world->BodyId(name)) * 180.0 / M_PI, 3.0) << name;
    out.push_back(r);
    if (!r.feasible) break;
  }
  return out;
}

// A set-down shift the STPIK check refuses is not made: arc_n10's target, gripped 1.6 cm off the
// tool centre, would be set down that much nearer O6, already in its slot 17 cm from p_t,f, where
// the controller lost the carry (finger 3 held off O6); the check refuses the whole shift, half
// of it is made, and the target is placed.
TEST(Relocator, ASetDownShiftTheCheckRefusesIsNotMade) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/arc_n10.yaml"));
  sim::World world(s);
  const RelocationOptions defaults;
  const std::vector<Relocation> moves = RelocateInTurnAndPlace(s, {"O6", "O3", "O5", "O4", "target"}, &world);
  ASSERT_EQ(moves.size(), 5u);
  const GripFigures& target = moves.back().grip;
  ASSERT_TRUE(target.measured);
  EXPECT_GT(target.set_down_wanted, 0.01);  // a shift was wanted
  EXPECT_LT(target.set_down_shift, target.set_down_wanted - 0.005);  // the whole, refused, not made
  EXPECT_NEAR(target.set_down_shift, 0.5 * target.set_down_wanted, 1e-9);  // half of it
  const std::array<double, 3> t = world.BodyPosition(world.BodyId("target"));
  EXPECT_LT(std::hypot(t[0] - s.target_place[0], t[1] - s.target_place[1]), defaults.place_tolerance);
}

// Half the shift where the whole is refused by the check: on the generated 40-obstacle level-6
// table of seed 2, O22 is gripped 2.4 cm off the tool centre after O9, O27 and O32; shifted by
// all of it, its set-down comes so near O27 in its slot that the check loses the path; carried as
// planned, it ends 2.5 cm off its place (misplaced); shifted by half, it is placed.
TEST(Relocator, AHalfShiftIsMadeWhereTheWholeOneIsRefused) {
  const scene::SceneSpec s = scene::GenerateChainScene(40, 6, 2);
  sim::World world(s);
  const std::vector<Relocation> moves = RelocateInTurnAndPlace(s, {"O9", "O27", "O32", "O22"}, &world);
  ASSERT_EQ(moves.size(), 4u);
  const GripFigures& o22 = moves.back().grip;
  ASSERT_TRUE(o22.measured);
  EXPECT_GT(o22.set_down_wanted, 0.01);
  EXPECT_NEAR(o22.set_down_shift, 0.5 * o22.set_down_wanted, 1e-9);  // half of it, exactly
}

// A box is taken square to its sides first, its fingers on two flat faces: a sugar box (3.8 x
// 8.9 x 17.5 cm) turned 0.8 rad, whose headings from the bearing meet it 15 degrees off its
// sides (a grip that turns the box as it closes, and slips 5.6 mm in the hand), is held by
// friction and set down upright in its slot. A cylinder keeps the headings from the bearing.
TEST(Relocator, ABoxIsTakenSquareToItsSides) {
  const scene::SceneSpec s = LoneBox(0.038, 0.089, 0.175, 0.8);
  sim::World world(s);
  const RelocationOptions defaults;
  const std::vector<GraspCandidate> grasps = SideGrasps(s, *s.Find("B"), {0.68, 0.05}, defaults.grasp, &world);
  ASSERT_GE(grasps.size(), 2u);
  EXPECT_LT(OffSquare(grasps[0].yaw, 0.8), 0.03);
  EXPECT_LT(OffSquare(grasps[1].yaw, 0.8), 0.03);
  EXPECT_EQ(grasps[0].off_square, 0.0);
  EXPECT_EQ(grasps[1].off_square, 0.0);
  // the others say how far off the sides they meet the box (within the 3-degree sampling)
  for (size_t k = 2; k < grasps.size(); ++k) EXPECT_NEAR(grasps[k].off_square, OffSquare(grasps[k].yaw, 0.8), 0.03);
  const Relocation r = Relocator(s, defaults).Relocate(world, "B", s.zone.slots);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  EXPECT_LT(OffSquare(r.approach_yaw, 0.8), 0.03);
  ASSERT_TRUE(r.grip.measured);
  EXPECT_FALSE(r.grip.weld);
  EXPECT_LE(r.grip.slip, defaults.max_slip);
  const std::array<double, 3> p = world.BodyPosition(world.BodyId("B"));
  EXPECT_LT(std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), 0.02);
  EXPECT_LT(world.BodyTilt(world.BodyId("B")) * 180.0 / M_PI, 3.0);
  const scene::SceneSpec round = ShapesScene();
  sim::World round_world(round);
  const std::vector<GraspCandidate> drum =
      SideGrasps(round, *round.Find("can"), {0.74, 0.0}, defaults.grasp, &round_world);
  ASSERT_FALSE(drum.empty());
  EXPECT_NEAR(drum[0].yaw, 0.0, 1e-9);  // the bearing of (0.74, 0)
  EXPECT_EQ(drum[0].off_square, -1.0);  // round: no side to be square to
}

// A box whose narrow side faces the base (a cracker box's 6 x 16 x 21 cm, square to it straight
// ahead) can be taken square only from the side, 90 deg off the bearing, where the arm meets
// joint 6's limit: refused no_ik with no blockers, and the answer says how far off the bearing
// its square grasps come.
TEST(Relocator, ABoxTakenSquareOnlyFromAsideSaysHowFarOffTheBearing) {
  auto cracker = [](double yaw) {
    return scene::LoadSceneText(
        "name: cracker\ntable: {size: [1.1, 1.7], center: [0.45, 0.0], height: 0.7}\nrobot: {base: [0.0, 0.0]}\n"
        "target: {name: target, shape: cylinder, radius: 0.03, height: 0.14, position: [0.45, -0.5], "
        "place: [0.35, -0.6]}\nobstacles:\n  - {name: B, shape: box, size: [0.06, 0.16, 0.21], position: [0.65, 0.0], "
        "yaw: " + std::to_string(yaw) + ", mass: 0.411}\nrelocation_zone:\n  slots: [[0.46, 0.55], [0.12, 0.76]]\n",
        "cracker.yaml", ".");
  };
  RelocationOptions kinematic;
  kinematic.physics = false;
  const scene::SceneSpec s = cracker(0.0);
  sim::World world(s);
  const Relocation r = Relocator(s, kinematic).Relocate(world, "B", s.zone.slots);
  ASSERT_FALSE(r.feasible);
  EXPECT_EQ(r.status, RelocationStatus::kNoIk) << r.detail;
  EXPECT_TRUE(r.blockers.empty());
  EXPECT_NE(r.detail.find("(square to its sides the hand comes 90 deg or more off the bearing from the base)"),
            std::string::npos)
      << r.detail;
  // turned 20 deg, its square grasps come 70 deg off the bearing, and the arm takes it
  const scene::SceneSpec turned = cracker(0.35);
  sim::World turned_world(turned);
  const Relocation t = Relocator(turned, kinematic).Relocate(turned_world, "B", turned.zone.slots);
  EXPECT_TRUE(t.feasible) << StatusName(t.status) << ": " << t.detail;
}

// A grip lost with a grasp off square to a box's sides says so, and why no square grasp was
// taken: the pudding box (3.5 x 11 x 8.9 cm) at (0.75, 0.25) turned 0.6 rad can be taken square
// only from 76 degrees off the base's bearing, where the arm cannot follow the approach; taken
// 15 degrees off its sides, the fingers lose it in the carry.
TEST(Relocator, AGripLostOffSquareSaysWhyNoSquareGraspWasTaken) {
  const scene::SceneSpec s = LoneBox(0.035, 0.11, 0.089, 0.6, {0.75, 0.25});
  sim::World world(s);
  const auto start = ObjectPositions(world, s);
  const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "B", s.zone.slots);
  ASSERT_FALSE(r.feasible);
  EXPECT_EQ(r.status, RelocationStatus::kGraspSlipped) << r.detail;
  EXPECT_EQ(r.refused_at, Stage::kPhysics);
  EXPECT_NE(r.detail.find("deg off square to its sides; square to them: STPIK check, approach"), std::string::npos)
      << r.detail;
  // refused, the world is as it was
  const std::array<double, 3> p = world.BodyPosition(world.BodyId("B"));
  EXPECT_LT(std::hypot(p[0] - start.at("B")[0], p[1] - start.at("B")[1]), 1e-9);
}

// Grasps by the shape: the bottle is taken by its body; the box only from headings where it is
// narrow enough; the drum from none, and its relocation is refused no_grasp_width with no
// blockers (moving others cannot make it narrower).
TEST(SideGrasps, HeightsAndHeadingsComeFromTheShape) {
  const scene::SceneSpec s = ShapesScene();
  sim::World world(s);
  GraspOptions o;
  const std::vector<GraspCandidate> bottle = SideGrasps(s, *s.Find("bottle"), {0.70, 0.30}, o, &world);
  ASSERT_FALSE(bottle.empty());
  for (const GraspCandidate& g : bottle) {
    EXPECT_GE(g.grasp_height, o.min_height - 1e-9);
    EXPECT_LE(g.grasp_height, 0.12);  // the body ends below 13 cm; the shoulder and neck above
  }
  o.max_width = 0.06;  // a hand that takes the brick (4 cm) square-on but not its 8 cm side
  std::array<double, 2> widths = {0, 0};
  const std::vector<GraspCandidate> brick = SideGrasps(s, *s.Find("brick"), {0.85, 0.0}, o, &world, &widths);
  ASSERT_FALSE(brick.empty());
  for (const GraspCandidate& g : brick) {
    const double across = std::abs(std::sin(g.yaw)) * 0.04 + std::abs(std::cos(g.yaw)) * 0.08;
    EXPECT_LE(across, 0.06 + 1e-6) << g.yaw;  // the fingers close along (-sin yaw, cos yaw)
  }
  EXPECT_LT(widths[0], 0.0401);
  EXPECT_GT(widths[1], 0.06);
  o = GraspOptions{};
  EXPECT_TRUE(SideGrasps(s, *s.Find("drum"), {0.66, -0.32}, o, &world, &widths).empty());
  RelocationOptions planning_only;
  planning_only.physics = false;
  const Relocation r = Relocator(s, planning_only).Relocate(world, "drum", s.zone.slots[1]);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.status, RelocationStatus::kNoGraspWidth);
  EXPECT_STREQ(StatusName(r.status), "no_grasp_width");
  EXPECT_TRUE(r.blockers.empty());
  EXPECT_NE(r.detail.find("14.0 cm across"), std::string::npos) << r.detail;
}

}  // namespace qtree::motion


namespace qtree::motion {
namespace {

// The planner's hand is the arm's: the Jaco2's the figures its description states, the Panda's
// its own capsules at home (its hand 2 x 10.5 cm across, level with the tool, 7.3 cm behind it;
// the open fingers 5 cm either side of the tool centre).
TEST(PlannerHand, IsTheStatedFiguresOrTheArmsOwnCapsules) {
  const sim::World jaco(scene::LoadScene(DataPath("scenes/free_test.yaml")));
  const HandVolume stated = PlannerHand(jaco);
  EXPECT_TRUE(stated.parts.empty());
  EXPECT_DOUBLE_EQ(stated.hand_radius, 0.045);
  EXPECT_DOUBLE_EQ(stated.wrist_back, 0.30);
  const sim::World panda(scene::LoadScene(DataPath("scenes/panda_scenario1.yaml")));
  const HandVolume own = PlannerHand(panda);
  ASSERT_FALSE(own.parts.empty());
  const auto hand = std::find_if(own.parts.begin(), own.parts.end(),
                                 [](const sim::HandPart& p) { return p.name == "panda_hand_col"; });
  ASSERT_NE(hand, own.parts.end());
  EXPECT_NEAR(hand->a[0], -0.073, 0.002);           // behind the tool centre
  EXPECT_NEAR(std::abs(hand->a[1]), 0.075, 0.002);  // across the approach
  EXPECT_NEAR(hand->a[2], 0.0, 1e-4);               // level with it
  EXPECT_NEAR(own.HalfWidth(), 0.105, 0.002);
  int fingers = 0;
  for (const sim::HandPart& p : own.parts) {
    if (!p.finger) continue;
    ++fingers;
    EXPECT_NEAR(std::abs(p.a[1]), 0.05, 0.002) << p.name;  // open
  }
  EXPECT_EQ(fingers, 2);
}

}  // namespace
}  // namespace qtree::motion
