// Tests for arm.
#include "api/arm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "api/plan.h"
#include "api/problem.h"
#include "api/scene.h"
#include "control/arm_reach.h"
#include "scene/arm_description.h"
#include "scene/mjcf_composer.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"
#include "scene/scene_spec.h"
#include "common/error.h"
#include "test_util.h"

namespace qtree::api {
namespace {

using qtree::testing::DataPath;
using qtree::testing::ReadText;
using qtree::testing::TempDir;
using qtree::testing::WriteFile;

// The 1-based line of the first line of `path` starting with `text`.
int LineOf(const std::string& path, const std::string& text) {
  const std::string all = ReadText(path);
  int line = 1;
  for (size_t at = 0; at < all.size(); ++at) {
    if ((at == 0 || all[at - 1] == '\n') && all.compare(at, text.size(), text) == 0) return line;
    line += all[at] == '\n';
  }
  return 0;
}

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

// The search's plan on a scene with physics, for `arm`: `sequence`, proven on the kinematic layer
// and every move verified in physics, held by friction (each slip under half the 5 mm allowed),
// the target on its place.
PlanResult ProvenAndVerified(const Scene& scene, const std::string& arm, const Sequence& sequence) {
  PlanOptions o;
  o.policy = "search";
  o.quiet = true;
  const PlanResult r = Plan(Problem::OfScene(scene), o);
  EXPECT_EQ(r.arm, arm);
  EXPECT_EQ(r.sequence, sequence);
  EXPECT_TRUE(r.optimal.value_or(false));
  EXPECT_TRUE(r.lazy);
  EXPECT_TRUE(r.physics_refusals.empty());
  EXPECT_EQ(r.steps.size(), sequence.size());
  if (r.steps.empty()) return r;
  const auto& place = scene.spec().target_place;
  bool placed = false;
  for (const auto& [name, p] : r.steps.back().positions) {
    if (name != "target") continue;
    placed = true;
    EXPECT_LT(std::hypot(p[0] - place[0], p[1] - place[1]), 0.02);  // on p_t,f
  }
  EXPECT_TRUE(placed);
  size_t slips = 0;
  for (const PlanStep& step : r.steps) {
    for (const MarginFigure& m : step.margins) {
      if (m.name != "slip_mm") continue;
      ++slips;
      EXPECT_LT(m.value, 2.5) << step.object;
    }
  }
  EXPECT_EQ(slips, sequence.size());
  return r;
}

// The reach is held to the band of the approach the arm takes: the Panda's 45 deg band reaches
// nearer the base than its radial one, so a reach from 0.45 m passes at its approach heading
// and is refused, at its line, once the description says it approaches radially.
TEST(CheckArm, HoldsTheReachToTheBandOfTheApproachTheArmTakes) {
  const std::string dir = TempDir("arm_heading");
  std::string text = ReadText(DataPath("mjcf/panda.yaml"));
  text.replace(text.find("mjcf: panda.xml"), 15, "mjcf: " + DataPath("mjcf/panda.xml"));
  text.replace(text.find("reach: [0.55, 0.85]"), 19, "reach: [0.45, 0.85]");
  const ArmReport near = CheckArm(WriteFile(dir + "/near.yaml", text));
  EXPECT_GT(near.reach.lo, 0.45);  // the radial band, as reported, starts farther out
  text.replace(text.find("approach_heading_deg: 45"), 24, "approach_heading_deg: 0");
  const std::string radial = WriteFile(dir + "/radial.yaml", text);
  try {
    CheckArm(radial);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].line, LineOf(radial, "reach:"));
    EXPECT_NE(std::string(e.what()).find("reach: expected within the band measured, 0.51"), std::string::npos) << e.what();
  }
}

// The Panda's chain on its scenario 1 table, in physics: the optimum proven for it on the
// kinematic layer and each move executed, held by friction, the target on its place.
TEST(PandaPlan, ScenarioOnesChainIsProvenForThePandaAndVerifiedInPhysics) {
  const Scene scene = Scene::Load(DataPath("scenes/panda_scenario1.yaml"));
  const PlanResult r = ProvenAndVerified(scene, "panda", {"O3", "O5", "O4", "target"});
  EXPECT_EQ(r.physics_calls, 4);
}

// A 6-joint arm qtree does not bundle, written from the UR5e's DH table and described from
// mjcf/README.md alone (tests/arms/ur5e): its description passes the check, with 6 joints and
// the band holding the reach it states.
TEST(UserArm, TheSixJointArmDescribedFromTheReadmePassesTheCheck) {
  const ArmReport r = CheckArm(DataPath("tests/arms/ur5e/ur5e.yaml"));
  EXPECT_EQ(r.name, "ur5e");
  ASSERT_EQ(r.joints.size(), 6u);
  EXPECT_LE(r.reach.lo, r.stated_reach[0]);
  EXPECT_GE(r.reach.hi, r.stated_reach[1]);
  EXPECT_NEAR(r.tool_at_home[2], 0.25, 0.002);  // the home `qtree arm home` proposed
}

// `qtree arm home` on the 6-joint arm: the level pose it proposes has the tool level at the
// point asked, the trial approaches tracked from it, and a keyframe of the model's sizes.
TEST(UserArm, TheHomeSearchProposesALevelPoseTheApproachesAreTrackedFrom) {
  ArmHomeOptions o;
  o.out = 0.65;
  o.tries = 30;
  o.candidates = 1;
  const ArmHomeReport r = FindArmHome(DataPath("tests/arms/ur5e/ur5e.yaml"), o);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_GT(r.level, 0);
  const ArmHomeCandidate& c = r.candidates.front();
  ASSERT_EQ(c.q.size(), 6u);
  EXPECT_GT(c.margin, 0.1);
  EXPECT_EQ(c.lines_tried, 12);
  EXPECT_GE(c.lines_tracked, 10);
  EXPECT_LT(c.best_lo, 0.6);  // a band around the home asked for
  EXPECT_GT(c.best_hi, 0.8);
  // the keyframe: the 6 joints and the two fingers (open), the 7 drives
  const std::string& k = c.keyframe;
  ASSERT_EQ(k.rfind("<key name=\"home\" qpos=\"", 0), 0u) << k;
  const size_t ctrl = k.find("ctrl=\"");
  ASSERT_NE(ctrl, std::string::npos);
  auto count = [](const std::string& list) {
    int n = 0;
    for (size_t i = 0; i < list.size(); ++i) n += list[i] != ' ' && (i == 0 || list[i - 1] == ' ');
    return n;
  };
  const size_t q0 = k.find("qpos=\"") + 6;
  EXPECT_EQ(count(k.substr(q0, k.find('"', q0) - q0)), 8) << k;
  EXPECT_EQ(count(k.substr(ctrl + 6, k.find('"', ctrl + 6) - ctrl - 6)), 7) << k;
  // the same seed proposes the same pose (the search alone: no band mapped)
  const std::vector<control::LevelHome> again = [] {
    const auto arm = scene::LoadArmDescriptionShared(DataPath("tests/arms/ur5e/ur5e.yaml"));
    sim::World world(scene::ComposedModel{ReadText(arm->mjcf), {}, {}, arm});
    world.ResetHome();
    sim::ArmKinematics kin(world);
    return control::FindLevelHomes(kin, 0.65, 0.25, 1, 30, 12);
  }();
  ASSERT_FALSE(again.empty());
  for (size_t k = 0; k < c.q.size(); ++k) EXPECT_EQ(again.front().q[static_cast<int>(k)], c.q[k]);
}

// The 6-joint arm planned on a small hand-laid table: the box before the target is moved first,
// the optimum proven on the kinematic layer (the STPIK with 6 joints checking every move) and
// each move executed in physics, held by friction, the target on its place.
TEST(UserArm, ASixJointArmIsPlannedOnASmallTableAndVerifiedInPhysics) {
  const Scene scene = Scene::Load(DataPath("tests/arms/ur5e/ur5e_table.yaml"));
  const PlanResult r = ProvenAndVerified(scene, "ur5e", {"B", "target"});
  EXPECT_EQ(r.oracle_calls, 5);
  EXPECT_EQ(r.physics_calls, 2);
  for (const PlanStep& step : r.steps) {
    for (const MarginFigure& m : step.margins) {
      if (m.name == "path_error_mm") EXPECT_LT(m.value, 15.0) << step.object;  // the wrist keeps up
    }
  }
}

// The check says how much of a joint's published speed its drive holds against its damping: all
// of it for the Jaco2, 13 % for the Panda's wrist (force 12 N m, damping 35 N m s/rad).
TEST(ArmDrives, TheCheckSaysWhatShareOfItsSpeedEachDriveHoldsAgainstItsJointsDamping) {
  const sim::ArmCheckReport jaco = sim::CheckArmModel(scene::LoadArmDescription(DataPath("mjcf/j2s7s300.yaml")));
  for (const sim::ArmJointFigures& j : jaco.joints) EXPECT_GT(j.held_speed, j.max_speed) << j.name;
  const sim::ArmCheckReport panda = sim::CheckArmModel(scene::LoadArmDescription(DataPath("mjcf/panda.yaml")));
  ASSERT_EQ(panda.joints.size(), 7u);
  EXPECT_NEAR(panda.joints[4].held_speed, 12.0 / 35.0, 1e-9);
  EXPECT_NE(panda.ToText().find("its drive holds 13 % of that speed"), std::string::npos);
  EXPECT_EQ(jaco.ToText().find("its drive holds"), std::string::npos);
}

// The hand's mistakes a user's description can make, each refused at its line: a tool site whose
// x is not the fingers' closing line, one beside the fingers, one behind them, and a hand too
// narrow for any object qtree's scenes hold.
TEST(ArmDrives, TheHandsMistakesAreRefusedAtTheirLines) {
  const std::string dir = TempDir("hand_mistakes");
  const std::string xml = ReadText(DataPath("tests/arms/ur5e/ur5e.xml"));
  const std::string yaml = ReadText(DataPath("tests/arms/ur5e/ur5e.yaml"));
  const std::string site = "<site name=\"ur_tcp\" pos=\"0 0 0.15\"";
  ASSERT_NE(xml.find(site), std::string::npos);
  struct Case {
    std::string tag, site, yaml_from, yaml_to, key, says;
  };
  const std::vector<Case> cases = {
      {"turned", site + " quat=\"0.70710678 0 0 0.70710678\"", "", "", "tool_site", "is not the fingers' closing line"},
      {"beside", "<site name=\"ur_tcp\" pos=\"0.1 0 0.15\"", "", "", "tool_site", "is not between the fingers"},
      {"behind", "<site name=\"ur_tcp\" pos=\"0 0 0.05\"", "", "", "tool_site", "does not point out past the fingers"},
      {"narrow", site, "max_width: 0.065", "max_width: 0.03", "max_width", "narrower than every object"},
  };
  for (const Case& c : cases) {
    std::string x = xml, y = yaml;
    x.replace(x.find(site), site.size(), c.site);
    WriteFile(dir + "/" + c.tag + ".xml", x);
    y.replace(y.find("mjcf: ur5e.xml"), 14, "mjcf: " + c.tag + ".xml");
    if (!c.yaml_from.empty()) y.replace(y.find(c.yaml_from), c.yaml_from.size(), c.yaml_to);
    const std::string path = WriteFile(dir + "/" + c.tag + ".yaml", y);
    const int line = LineOf(path, c.key == "max_width" ? "  max_width:" : c.key + ":");
    ASSERT_GT(line, 0) << c.key;
    try {
      sim::CheckArmModel(scene::LoadArmDescription(path));
      ADD_FAILURE() << c.tag << ": accepted";
    } catch (const InputError& e) {
      bool found = false;
      for (const InputProblem& p : e.problems()) {
        if (p.message.find(c.says) == std::string::npos) continue;
        found = true;
        EXPECT_EQ(p.file, path);
        EXPECT_EQ(p.line, line) << c.tag << ": " << p.message;
      }
      EXPECT_TRUE(found) << c.tag << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace qtree::api
