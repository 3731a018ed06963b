// Tests for arm.
#include "api/arm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "api/plan.h"
#include "api/problem.h"
#include "api/scene.h"
#include "scene/scene_spec.h"
#include "common/error.h"
#include "test_util.h"

namespace qtree::api {
namespace {

using qtree::testing::DataPath;
using qtree::testing::ReadText;
using qtree::testing::TempDir;
using qtree::testing::WriteFile;

TEST(CheckArm, MapsEachBundledArmsBandAroundTheReachItsDescriptionStates) {
  const ArmReport jaco = CheckArm(DataPath("mjcf/j2s7s300.yaml")), panda = CheckArm(DataPath("mjcf/panda.yaml"));
  for (const ArmReport* r : {&jaco, &panda}) {
    ASSERT_EQ(r->reach.rows.size(), 15u) << r->name;  // 3 heights x 5 headings
    EXPECT_LE(r->reach.lo, r->stated_reach[0]) << r->name;
    EXPECT_GE(r->reach.hi, r->stated_reach[1]) << r->name;
    for (const sim::ReachBand::Row& row : r->reach.rows) {
      if (row.heading != 0.0) continue;
      // the radial walk ends on the arm itself, out of reach past the band
      EXPECT_FALSE(row.stop_out.empty()) << r->name << " " << row.height;
      EXPECT_LT(row.hi, 1.05) << r->name << " " << row.height;
    }
  }
  // the arms differ where it was measured: the Panda's band is narrower than the Jaco2's
  EXPECT_GT(jaco.reach.hi, panda.reach.hi + 0.03);
  EXPECT_LT(jaco.reach.lo, panda.reach.lo);
}

TEST(CheckArm, RefusesAReachPastTheMeasuredBandAtItsLine) {
  const std::string dir = TempDir("arm_reach");
  std::string text = ReadText(DataPath("mjcf/j2s7s300.yaml"));
  text.replace(text.find("mjcf: j2s7s300.xml"), 18, "mjcf: " + DataPath("mjcf/j2s7s300.xml"));
  text.replace(text.find("reach: [0.50, 0.95]"), 19, "reach: [0.50, 1.20]");
  const std::string path = WriteFile(dir + "/far.yaml", text);
  try {
    CheckArm(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, path);
    EXPECT_GT(e.problems()[0].line, 0);
    EXPECT_NE(std::string(e.what()).find("reach: expected within the band measured, 0.48 .. 0.97 m"), std::string::npos)
        << e.what();
  }
}

// The Panda's chain on its scenario 1 table, in physics: the optimum proven for it on the
// kinematic layer and each move executed, held by friction, the target on its place.
TEST(PandaPlan, ScenarioOnesChainIsProvenForThePandaAndVerifiedInPhysics) {
  PlanOptions o;
  o.policy = "search";
  o.quiet = true;
  const Scene scene = Scene::Load(DataPath("scenes/panda_scenario1.yaml"));
  const PlanResult r = Plan(Problem::OfScene(scene), o);
  EXPECT_EQ(r.arm, "panda");
  EXPECT_EQ(r.sequence, (Sequence{"O3", "O5", "O4", "target"}));
  ASSERT_TRUE(r.optimal.has_value());
  EXPECT_TRUE(*r.optimal);
  EXPECT_TRUE(r.lazy);
  EXPECT_EQ(r.physics_calls, 4);
  EXPECT_TRUE(r.physics_refusals.empty());
  ASSERT_EQ(r.steps.size(), 4u);
  const auto& place = scene.spec().target_place;
  for (const auto& [name, p] : r.steps.back().positions) {
    if (name != "target") continue;
    EXPECT_LT(std::hypot(p[0] - place[0], p[1] - place[1]), 0.02);  // on p_t,f
  }
  int slips = 0;
  for (const PlanStep& step : r.steps) {
    for (const MarginFigure& m : step.margins) {
      if (m.name != "slip_mm") continue;
      ++slips;
      EXPECT_LT(m.value, 2.5) << step.object;  // held by friction, under half the 5 mm allowed
    }
  }
  EXPECT_EQ(slips, 4);
}

}  // namespace
}  // namespace qtree::api
