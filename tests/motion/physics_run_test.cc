// Tests for physics_run: an object's friction in the contacts of a move executed in physics.
#include "motion/physics_run.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <string>
#include <vector>

#include "motion/relocator.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::motion {
namespace {

using qtree::testing::DataPath;

// free_test with B's mass and friction (and the table's) as given.
scene::SceneSpec FreeTestWith(double mass, double friction, double table_friction = 1.0) {
  scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  for (scene::ObjectSpec* o : s.MutableObjects()) {
    if (o->name != "B") continue;
    o->mass = mass;
    o->friction = friction;
  }
  s.table.friction = table_friction;
  return s;
}

// The sliding friction of every contact MuJoCo made between `object` and a geom whose name
// starts with `other`, at every step of the move.
struct ContactLog {
  std::vector<double> friction;
  void Watch(const sim::World& w, const std::string& object, const std::string& other) {
    const mjModel* m = w.model();
    const mjData* d = w.data();
    for (int i = 0; i < d->ncon; ++i) {
      const char* g1 = mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom1);
      const char* g2 = mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom2);
      if (g1 == nullptr || g2 == nullptr) continue;
      const std::string a = g1, b = g2;
      if ((a == object && b.rfind(other, 0) == 0) || (b == object && a.rfind(other, 0) == 0)) {
        friction.push_back(d->contact[i].friction[0]);
      }
    }
  }
};

// During a grasp the contacts of the fingers with the object carry the pair's coefficient, from
// the object's surface (0.3) and the pads' (2); its contacts with the table, from the table's (0.5).
TEST(FreeTestFriction, TheContactsOfAGraspCarryThePairsFriction) {
  const scene::SceneSpec s = FreeTestWith(0.3, 0.3, 0.5);
  sim::World world(s);
  ContactLog pads, table;
  world.set_step_observer([&](const sim::World& w) {
    pads.Watch(w, "B", "finger");
    table.Watch(w, "B", "table_top");
  });
  const Relocation r = Relocator(s, RelocationOptions{}).Relocate(world, "B", s.zone.slots[0]);
  ASSERT_TRUE(r.feasible) << StatusName(r.status) << ": " << r.detail;
  ASSERT_GT(pads.friction.size(), 100u);  // the fingers held it for many steps
  ASSERT_GT(table.friction.size(), 100u);
  for (double f : pads.friction) ASSERT_NEAR(f, std::sqrt(0.3 * 2.0), 1e-9);
  for (double f : table.friction) ASSERT_NEAR(f, std::sqrt(0.3 * 0.5), 1e-9);
}

struct Held {
  bool feasible;
  double slip;  // m
  std::string detail;
};

Held Relocated(const scene::SceneSpec& s, const RelocationOptions& o = RelocationOptions{}) {
  sim::World world(s);
  const Relocation r = Relocator(s, o).Relocate(world, "B", s.zone.slots[0]);
  return {r.feasible, r.grip.slip, StatusName(r.status) + std::string(": ") + r.detail};
}

// The hold over friction: a box of 0.3 and of 1 kg held alone at the friction of 1, 0.3 and
// 0.05. The hand's squeeze holds it down to the lowest coefficient a scene may give (0.05:
// 0.32 against the pads) with the slip under a fifth of its limit: what moves the box in the
// hand is the pads' compliance, which the heavier box loads more at every friction (0.4-0.6 mm
// at 0.3 kg, 0.7-0.8 mm at 1 kg).
TEST(FreeTestFriction, TheBoxIsHeldDownTo005AndTheHeavierOneSitsDeeperInThePads) {
  std::vector<std::vector<Held>> sweeps;
  for (const double mass : {0.3, 1.0}) {
    std::vector<Held>& sweep = sweeps.emplace_back();
    for (const double friction : {1.0, 0.3, 0.05}) {
      sweep.push_back(Relocated(FreeTestWith(mass, friction)));
      EXPECT_TRUE(sweep.back().feasible) << mass << " kg, friction " << friction << ": " << sweep.back().detail;
      EXPECT_LT(sweep.back().slip, 0.001) << mass << " kg, friction " << friction;
    }
  }
  for (size_t k = 0; k < 3; ++k) EXPECT_GT(sweeps[1][k].slip, sweeps[0][k].slip + 5e-5) << "friction rung " << k;
}

// A household object at its published mass whose answer only its friction changes, at the
// default limits: the potted-meat can (5 x 9.7 x 8.3 cm, 0.37 kg) at (0.60, -0.25) turned 0.6
// rad is held at friction 1 and slips out of the fingertips at 0.1 (tools/grip_sweep.py).
TEST(FreeTestFriction, APottedMeatCanAtFrictionOneIsHeldAndAtATenthSlips) {
  auto at = [](double friction) {
    const std::string text =
        "name: grip\ntable: {size: [1.1, 1.7], center: [0.45, 0.0], height: 0.7}\nrobot: {base: [0.0, 0.0]}\n"
        "target: {name: target, shape: cylinder, radius: 0.03, height: 0.14, position: [0.45, -0.5], place: [0.35, -0.6], "
        "mass: 0.2}\nobstacles:\n  - {name: B, shape: box, size: [0.05, 0.097, 0.083], position: [0.6, -0.25], yaw: 0.6, "
        "mass: 0.37, friction: " + std::to_string(friction) + "}\nrelocation_zone:\n  slots: [[0.46, 0.55], [0.36, 0.62]]\n";
    const std::string dir = qtree::testing::TempDir("potted_" + std::to_string(friction));
    return scene::LoadScene(qtree::testing::WriteFile(dir + "/grip.yaml", text));
  };
  const Held grippy = Relocated(at(1.0));
  EXPECT_TRUE(grippy.feasible) << grippy.detail;
  const Held slippery = Relocated(at(0.1));
  EXPECT_FALSE(slippery.feasible);
  EXPECT_NE(slippery.detail.find("grasp_slipped"), std::string::npos) << slippery.detail;
}

// Every quantity the verdict reads is reported beside the limit it is held to: a held move
// measures all of them, each inside its limit, the slip the same as the grip's.
TEST(FreeTestMargins, AHeldMoveReportsEveryQuantityBesideItsLimit) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  sim::World world(s);
  const RelocationOptions o;
  const Relocation r = Relocator(s, o).Relocate(world, "B", s.zone.slots[0]);
  ASSERT_TRUE(r.feasible) << r.detail;
  const Margins& m = r.margins;
  EXPECT_TRUE(m.held);
  int measured = 0;
  auto visit = [&](const char* name, Margin Margins::*member, double) {
    const Margin& x = m.*member;
    EXPECT_TRUE(x.measured) << name;
    measured += x.measured;
    EXPECT_GT(x.Headroom(), 0.0) << name << " " << x.value << " against " << x.limit;
  };
  Margins::Fields(visit);
  EXPECT_EQ(measured, 10);
  EXPECT_DOUBLE_EQ(m.slip.value, r.grip.slip);
  EXPECT_DOUBLE_EQ(m.slip.limit, o.max_slip);
  EXPECT_DOUBLE_EQ(m.hand_turn.limit, o.max_hand_tilt_deg);
  EXPECT_TRUE(m.lift.at_least);
  EXPECT_GE(m.lift.value, o.lift_min);
  EXPECT_DOUBLE_EQ(m.place_error.limit, o.place_tolerance);
  EXPECT_DOUBLE_EQ(m.others_moved.limit, o.others_tolerance);
  EXPECT_GT(m.path_error.value, 0.0);
  EXPECT_GT(m.arm_clearance.value, m.arm_clearance.limit);
  EXPECT_GE(m.solver_iterations.value, 1.0);
  EXPECT_LE(m.solver_iterations.value, m.solver_iterations.limit);
  // where B ended, as the place check reads it
  const auto p = world.BodyPosition(world.BodyId("B"));
  EXPECT_NEAR(m.place_error.value, std::hypot(p[0] - r.destination[0], p[1] - r.destination[1]), 1e-9);
}

// A refused move keeps the margins of the run that refused it: judged with a slip limit under
// the slip it had, the slip's margin is past its limit and the verdict says so.
TEST(FreeTestMargins, ARefusedMoveShowsTheMarginItFailedOn) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  RelocationOptions o;
  o.max_slip = 0.0005;
  o.physics_attempts = 1;
  sim::World world(s);
  const Relocation r = Relocator(s, o).Relocate(world, "B", s.zone.slots[0]);
  ASSERT_FALSE(r.feasible);
  EXPECT_EQ(r.status, RelocationStatus::kGraspSlipped) << r.detail;
  EXPECT_FALSE(r.margins.held);
  ASSERT_TRUE(r.margins.slip.measured);
  EXPECT_LT(r.margins.slip.Headroom(), 0.0);
  EXPECT_GT(r.margins.slip.value, o.max_slip);
}

// A move whose verdict came within the band of a limit is judged again at the reference
// fidelity, and answered with that run: free_test's B slips about 0.6 mm; against a limit 5 %
// above that it lies inside a 20 % band, against the 5 mm one outside it.
TEST(FreeTestMargins, AMoveWithinTheBandIsJudgedAgainAtTheReference) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  auto relocate = [&](double max_slip, double band) {
    RelocationOptions o;
    o.max_slip = max_slip;
    o.adjudicate_band = band;
    o.physics_attempts = 1;
    sim::World world(s);
    return Relocator(s, o).Relocate(world, "B", s.zone.slots[0]);
  };
  const Relocation plain = relocate(0.005, 0.0);
  ASSERT_TRUE(plain.feasible) << plain.detail;
  EXPECT_FALSE(plain.margins.adjudicated);
  const Relocation outside = relocate(0.005, 0.2);
  EXPECT_FALSE(outside.margins.adjudicated);  // 88 % of the limit left
  EXPECT_EQ(outside.margins.slip.value, plain.margins.slip.value);
  const double limit = plain.margins.slip.value * 1.05;  // 5 % left: inside the band
  const Relocation inside = relocate(limit, 0.2);
  EXPECT_TRUE(inside.margins.adjudicated);
  ASSERT_TRUE(inside.margins.slip.measured);
  EXPECT_NE(inside.margins.slip.value, plain.margins.slip.value);  // measured again, at 0.5 ms
  EXPECT_GT(inside.timing.simulated, plain.timing.simulated);     // both runs simulated
  // the answer is the reference run's verdict on its own slip
  EXPECT_EQ(inside.feasible, inside.margins.slip.value <= limit) << inside.detail;
  if (!inside.feasible) {
    EXPECT_NE(inside.detail.find("judged again at a 0.5 ms step"), std::string::npos) << inside.detail;
  }
}

}  // namespace
}  // namespace qtree::motion
