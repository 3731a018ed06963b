// Tests for commands.
#include "cli/commands.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "test_util.h"

namespace qtree::cli {
namespace {

using qtree::testing::DataPath;
using qtree::testing::RunQtree;
using qtree::testing::TempDir;

TEST(Cli, SceneCheckSummarisesAndExitsZero) {
  const auto r = RunQtree("scene check " + DataPath("scenes/scenario1.yaml"), "check");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("target"), std::string::npos);
  EXPECT_NE(r.out.find("O5"), std::string::npos);
}

TEST(Cli, SceneCheckJsonListsObjects) {
  const auto r = RunQtree("scene check --json " + DataPath("scenes/scenario1.yaml"), "json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // every object of the scene, the fixture too, each settled where it stands: a few mm at most
  std::set<std::string> names;
  for (const nlohmann::json& o : j.at("objects")) {
    names.insert(o.at("name").get<std::string>());
    EXPECT_LT(o.at("moved").get<double>(), 0.005) << o.dump();  // m
    EXPECT_LT(o.at("tilt_deg").get<double>(), 3.0) << o.dump();
  }
  EXPECT_EQ(names, (std::set<std::string>{"target", "O1", "O2", "O3", "O4", "O5", "crate"}));
}

TEST(Cli, BadSceneExitsTwoNamingFileAndLine) {
  const std::string dir = TempDir("cli_bad");
  const std::string path = qtree::testing::WriteFile(dir + "/s.yaml", "name: x\ntable: 3\n");
  const auto r = RunQtree("scene mjcf " + path + " -o " + dir + "/out.xml", "bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":2:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.xml"));  // nothing written
}

TEST(Cli, ArmCheckReportsTheBundledArmAndRefusesAMistakeAtItsLine) {
  const auto good = RunQtree("arm check " + DataPath("mjcf/j2s7s300.yaml") + " --json", "arm_good");
  ASSERT_EQ(good.exit_code, 0) << good.err;
  const nlohmann::json j = nlohmann::json::parse(good.out);
  EXPECT_EQ(j["name"], "jaco2");
  ASSERT_EQ(j["joints"].size(), 7u);
  EXPECT_NEAR(j["joints"][1]["range"][0].get<double>(), 47.0 * M_PI / 180.0, 1e-4);  // joint 2 from 47 deg (0.8203 rad in the MJCF)
  const std::string dir = TempDir("cli_arm");
  std::string text = qtree::testing::ReadText(DataPath("mjcf/j2s7s300.yaml"));
  text.replace(text.find("mjcf: j2s7s300.xml"), 18, "mjcf: " + DataPath("mjcf/j2s7s300.xml"));
  text.replace(text.find("tool_site: tcp"), 14, "tool_site: nosuch");
  const std::string bad = qtree::testing::WriteFile(dir + "/arm.yaml", text);
  const auto r = RunQtree("arm check " + bad, "arm_bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad + ":12: tool_site: no site 'nosuch'"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  // a scene naming the Panda: checked, composed and planned, the plan saying for which arm
  std::string scene = qtree::testing::ReadText(DataPath("scenes/free_test.yaml"));
  scene.replace(scene.find("  base: [0.0, 0.0]\n"), 19, "  base: [0.0, 0.0]\n  arm: panda\n");
  const std::string panda = qtree::testing::WriteFile(dir + "/panda_free.yaml", scene);
  EXPECT_EQ(RunQtree("scene check " + panda, "arm_scene_check").exit_code, 0);
  const auto plan = RunQtree("plan " + panda + " --no-physics --json", "arm_scene_plan");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const nlohmann::json p = nlohmann::json::parse(plan.out);
  EXPECT_EQ(p["arm"], "panda");
  EXPECT_EQ(p["sequence"], nlohmann::json::array({"B", "target"}));
  // the target, B, the target: the Panda's hand (21 cm across, its own capsules in planning)
  // finds B in the way of the target's approach at once
  EXPECT_EQ(p["oracle_calls"], 3);
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(RunQtree("scene frobnicate", "usage").exit_code, 2);
  EXPECT_EQ(RunQtree("", "empty").exit_code, 2);
}

TEST(Cli, SceneMjcfWritesModelAndMeshes) {
  const std::string dir = TempDir("cli_mjcf");
  const auto r = RunQtree("scene mjcf " + DataPath("scenes/mesh_test.yaml") + " -o " + dir +
                              "/m.xml", "mjcf");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/m.xml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/bottle.stl"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/mug.stl"));
  // stock MuJoCo compiles it
  EXPECT_EQ(0, std::system(("mujoco-compile " + dir + "/m.xml " + dir + "/m.mjb >/dev/null").c_str()));
}

TEST(Cli, SceneGenerateIsReproducible) {
  const auto a = RunQtree("scene generate --obstacles 6 --seed 11", "gen_a");
  const auto b = RunQtree("scene generate --obstacles 6 --seed 11", "gen_b");
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("O6"), std::string::npos);
}

}  // namespace
}  // namespace qtree::cli

namespace qtree::cli {
namespace {

// The JSON of a plan without its "timing" block.
std::string WithoutTiming(const std::string& json) {
  const size_t at = json.find("\"timing\"");
  return at == std::string::npos ? json : json.substr(0, at);
}

TEST(Cli, PlanIsByteIdenticalForTheSameSeed) {
  const std::string args =
      "plan --synthetic " + DataPath("scenes/synthetic/paper_n10.yaml") + " --policy heg --seed 5 --json";
  const auto a = RunQtree(args, "plan_a");
  const auto b = RunQtree(args, "plan_b");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(WithoutTiming(a.out), WithoutTiming(b.out));
  EXPECT_NE(a.out.find("\"optimal\": true"), std::string::npos) << a.out;
  // progress goes to stderr, machine output to stdout
  EXPECT_NE(a.err.find("episode"), std::string::npos);
  EXPECT_EQ(a.out.find("episode "), std::string::npos);
}

TEST(Cli, PlanWithoutAFeasibleSequenceExitsOne) {
  const std::string dir = TempDir("cli_nosol");
  const std::string path = qtree::testing::WriteFile(
      dir + "/s.yaml", "target: T\nobjects: [A]\naccess:\n  A: [[]]\n  T: []\n");
  const auto r = RunQtree("plan --synthetic " + path + " --policy heg --quiet", "nosol");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("target not reached"), std::string::npos);
}

TEST(Cli, BadSyntheticFileExitsTwoWithItsLine) {
  const std::string dir = TempDir("cli_badsyn");
  const std::string path = qtree::testing::WriteFile(
      dir + "/s.yaml", "target: T\nobjects: [A]\naccess:\n  A: [[B]]\n  T: [[A]]\n");
  const auto r = RunQtree("plan --synthetic " + path, "badsyn");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":4:"), std::string::npos) << r.err;
  EXPECT_NE(RunQtree("plan --synthetic " + path + " --policy greedy", "badpol").err.find("--policy"),
            std::string::npos);
}

TEST(Cli, RelocateAnswersWithReasonAndBlockers) {
  const std::string scene = DataPath("scenes/free_test.yaml");
  const auto blocked = RunQtree("relocate " + scene + " --object target --no-physics --json", "reloc");
  ASSERT_EQ(blocked.exit_code, 0) << blocked.err;
  EXPECT_NE(blocked.out.find("\"feasible\": false"), std::string::npos) << blocked.out;
  EXPECT_NE(blocked.out.find("\"blockers\""), std::string::npos);
  EXPECT_NE(blocked.out.find("\"timing\""), std::string::npos);
  // a relocated obstacle: where it went and how many ways of the objects still to move it closes
  const auto moved = RunQtree("relocate " + scene + " --object A --no-physics --json", "reloc_a");
  ASSERT_EQ(moved.exit_code, 0) << moved.err;
  const auto a = nlohmann::json::parse(moved.out);
  EXPECT_TRUE(a["feasible"].get<bool>());
  ASSERT_TRUE(a.contains("ways_closed")) << moved.out;
  EXPECT_GE(a["ways_closed"].get<int>(), 0);
  EXPECT_FALSE(nlohmann::json::parse(blocked.out).contains("ways_closed"));
  EXPECT_EQ(RunQtree("relocate " + scene + " --object nosuch", "reloc_bad").exit_code, 2);
  EXPECT_EQ(RunQtree("relocate " + scene + " --object target --after Z", "reloc_bad2").exit_code, 2);
}

// The bundled scenarios have the structure their files claim: a unique optimum at the paper's
// level, found by exhaustive search with the motion layer (planning and STPIK check), with a
// known number of oracle calls and of feasible sequences: scenario 1 (15, where the paper's has
// 10: its two objects apart from the chain can be moved at any time, the second after the
// first), and the arc layouts scenarios 2 and 3 had before they became clutter (the clutter's
// exhaustive searches take minutes: see the search below). It also counts the answers that
// break monotonicity: none on scenario 1; on arc_n10 15, where the carries of its free objects
// O9 and O10 are closed by the set-downs of O5 and of each other (the first: O10 after O6, O3,
// O5), and where a carry that goes round the base on an arc takes a slot the next one needed; on
// arc_n15 two, both about its free box O15, taken square to its sides: O15 after the whole
// chain, O4 after the chain's first ones and O15. The examples are the first five.
TEST(Cli, SceneAnalyzeFindsTheBundledScenariosChains) {
  struct Expected {
    const char* scene;
    std::vector<std::string> optimal;
    int calls;
    int feasible;
    int violations;
  };
  const std::vector<Expected> all = {
      {"scenario1", {"O3", "O5", "O4", "target"}, 83, 15, 0},
      {"arc_n10", {"O6", "O3", "O5", "O4", "target"}, 389, 2, 15},
      {"arc_n15", {"O7", "O6", "O3", "O5", "O4", "target"}, 266, 1, 2}};
  for (const Expected& e : all) {
    const auto r = RunQtree("scene analyze " + DataPath(std::string("scenes/") + e.scene + ".yaml") +
                                " --no-physics --json",
                            std::string("analyze_") + e.scene);
    ASSERT_EQ(r.exit_code, 0) << e.scene << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["optimal"].get<std::vector<std::string>>(), e.optimal) << e.scene;
    EXPECT_EQ(j["optimal_level"].get<int>(), static_cast<int>(e.optimal.size())) << e.scene;
    EXPECT_EQ(j["optimal_sequences"].get<int>(), 1) << e.scene;
    EXPECT_EQ(j["oracle_calls"].get<int>(), e.calls) << e.scene;
    EXPECT_EQ(j["feasible_sequences"].get<int>(), e.feasible) << e.scene;
    EXPECT_FALSE(j["truncated"].get<bool>());
    EXPECT_EQ(j["monotonicity_violations"].get<int>(), e.violations) << e.scene;
    EXPECT_EQ(j["violation_examples"].size(), static_cast<size_t>(std::min(e.violations, 5))) << e.scene;
    if (e.violations > 0) {
      const std::string first = e.scene == std::string("arc_n10") ? "O10 refused after {O6, O3, O5}"
                                                                   : "O15 refused after {O7, O6, O3, O5, O4}";
      EXPECT_EQ(j["violation_examples"][0].get<std::string>().rfind(first, 0), 0u) << j["violation_examples"];
    }
    EXPECT_NE(r.err.find("analyze: done"), std::string::npos) << r.err;  // progress on stderr
    EXPECT_NE(r.err.find("calls feasible"), std::string::npos) << r.err;  // wall time by outcome
    EXPECT_NE(r.err.find("calls refused_in_check"), std::string::npos) << r.err;
  }
}

// With physics the analysis asks physics only what the kinematic layer allows (the lazy
// proof's relaxation, stated in the JSON); --proof physics asks physics every question. On
// free_test both count the same: 7 questions, 4 of them refused on the kinematic layer.
TEST(Cli, ThePhysicsAnalysisAsksPhysicsOnlyWhatTheKinematicLayerAllows) {
  const std::string scene = DataPath("scenes/free_test.yaml");
  const auto lazy = RunQtree("scene analyze " + scene + " --json", "analyze_lazy");
  const auto all = RunQtree("scene analyze " + scene + " --json --proof physics", "analyze_all");
  ASSERT_EQ(lazy.exit_code, 0) << lazy.err;
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const auto l = nlohmann::json::parse(lazy.out), a = nlohmann::json::parse(all.out);
  for (const char* key : {"optimal", "optimal_sequences", "feasible_sequences", "oracle_calls", "monotonicity_violations"}) {
    EXPECT_EQ(l[key], a[key]) << key;
  }
  EXPECT_EQ(l["optimal"].get<std::vector<std::string>>(), (std::vector<std::string>{"B", "target"}));
  EXPECT_EQ(l["oracle"], "physics");
  EXPECT_EQ(l["proof"], "lazy");
  EXPECT_EQ(l["physics_questions"].get<int>(), 3);
  EXPECT_EQ(l["kinematic_refusals"].get<int>(), 4);
  EXPECT_EQ(l["physics_questions"].get<int>() + l["kinematic_refusals"].get<int>(), l["oracle_calls"].get<int>());
  EXPECT_EQ(l["assumptions"], nlohmann::json::array({"physics_refuses_what_kinematics_refuses"}));
  EXPECT_EQ(a["proof"], "physics");
  EXPECT_FALSE(a.contains("physics_questions"));
  // only the physics questions reached the physics run: feasible ones, or refused in physics
  EXPECT_NE(lazy.err.find("calls feasible"), std::string::npos) << lazy.err;
  EXPECT_EQ(lazy.err.find("calls refused_in_check"), std::string::npos) << lazy.err;
  EXPECT_NE(all.err.find("calls refused_in_check"), std::string::npos) << all.err;
}

TEST(Cli, BenchPrintsThePapersTable) {
  const std::string dir = TempDir("cli_bench");
  const auto r = RunQtree("bench --synthetic " + DataPath("scenes/synthetic/paper_n5.yaml") +
                              " --runs 5 --csv " + dir + "/runs.csv",
                          "bench");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("MP_call"), std::string::npos);
  EXPECT_NE(r.out.find("heg"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/runs.csv"));
  // Fig. 4 and 5 as a PNG
  const auto plotted = RunQtree("bench --synthetic " + DataPath("scenes/synthetic/paper_n5.yaml") +
                                    " --runs 5 --plot " + dir + "/fig.png",
                                "bench_plot");
  EXPECT_EQ(plotted.exit_code, 0) << plotted.err;
  std::ifstream png(dir + "/fig.png", std::ios::binary);
  std::string magic(4, '\0');
  png.read(&magic[0], 4);
  EXPECT_EQ(magic.substr(1, 3), "PNG");
  EXPECT_EQ(RunQtree("bench --synthetic " + DataPath("scenes/synthetic/paper_n5.yaml") +
                         " --runs 2 --plot /nonexistent/dir/fig.png",
                     "bench_plot_bad")
                .exit_code,
            2);
}

}  // namespace
}  // namespace qtree::cli

namespace qtree::cli {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

TEST(Cli, RenderReplaysAPlanIdenticallyTwice) {
  const std::string dir = TempDir("render_plan");
  const std::string plan = qtree::testing::WriteFile(dir + "/plan.json", "{\"sequence\": [\"B\"]}\n");
  const std::string args = "render " + DataPath("scenes/free_test.yaml") + " --plan " + plan +
                           " --fps 1 --width 160 --height 120 -o ";
  const auto a = RunQtree(args + dir + "/a", "render_a");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = RunQtree(args + dir + "/b", "render_b");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  int frames = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/a")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frame_", 0) != 0) continue;
    ++frames;
    EXPECT_EQ(Slurp(e.path().string()), Slurp(dir + "/b/" + name)) << name;
  }
  EXPECT_GT(frames, 10);
  EXPECT_TRUE(std::filesystem::exists(dir + "/a/keyframes.png"));
  EXPECT_NE(Slurp(dir + "/a/plan.json").find("\"feasible\": true"), std::string::npos);
}

TEST(Cli, RenderRefusesBadPlansWithNothingWritten) {
  const std::string dir = TempDir("render_bad");
  const std::string scene = DataPath("scenes/free_test.yaml");
  auto run = [&](const std::string& plan, const std::string& out, const std::string& tag) {
    return RunQtree("render " + scene + " --plan " + plan + " --fps 1 -o " + out, tag);
  };
  EXPECT_EQ(run(dir + "/missing.json", dir + "/o1", "r_missing").exit_code, 2);
  // every problem named with the line and column of the value
  const std::string unknown = qtree::testing::WriteFile(dir + "/u.json", "{\n  \"sequence\": [\"B\",\n    \"Z\"]\n}");
  const auto u = run(unknown, dir + "/o2", "r_unknown");
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_NE(u.err.find("u.json:3:5: \"sequence\" names \"Z\""), std::string::npos) << u.err;
  const std::string steps = qtree::testing::WriteFile(
      dir + "/s.json", "{\"sequence\": [\"B\"],\n \"steps\": [{\"positions\": {\"B\": [1, 2]}}]}");
  const auto st = run(steps, dir + "/o4", "r_steps");
  EXPECT_EQ(st.exit_code, 2);
  EXPECT_NE(st.err.find("s.json:2:32: \"steps\"[0].positions.B: expected [x, y, z]"), std::string::npos) << st.err;
  const std::string broken = qtree::testing::WriteFile(dir + "/b.json", "{\"sequence\":\n [\"B\" \"C\"]}");
  const auto br = run(broken, dir + "/o5", "r_broken");
  EXPECT_EQ(br.exit_code, 2);
  EXPECT_NE(br.err.find("b.json:2:"), std::string::npos) << br.err;
  // a render's summary is not a plan: said so, with the file to give instead
  const std::string summary = qtree::testing::WriteFile(
      dir + "/summary.json", "{\"sequence\": [\"B\", \"target\"],\n \"steps\": [{\"object\": \"B\", \"control_steps\": 9860, \"frames\": 256}]}");
  const auto sm = run(summary, dir + "/o7", "r_summary");
  EXPECT_EQ(sm.exit_code, 2);
  EXPECT_NE(sm.err.find("summary.json:2:11: this is a render's summary"), std::string::npos) << sm.err;
  EXPECT_NE(sm.err.find("plan_trained.json"), std::string::npos) << sm.err;
  // a fixture is never relocated: not in a plan, nor asked of the motion layer
  const std::string s1 = DataPath("scenes/scenario1.yaml");
  const std::string crate = qtree::testing::WriteFile(dir + "/f.json", "{\"sequence\": [\"crate\", \"target\"]}");
  const auto f = RunQtree("render " + s1 + " --plan " + crate + " --fps 1 -o " + dir + "/o6", "r_fixture");
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("f.json:1:15: \"sequence\" names crate, a fixture of"), std::string::npos) << f.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o6"));
  for (const std::string& args : {std::string("--object crate"), std::string("--object target --after crate")}) {
    const auto r = RunQtree("relocate " + s1 + " --no-physics " + args, "r_fixture_relocate");
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("'crate' is a fixture of"), std::string::npos) << r.err;
  }
  // the target first is occluded in this scene
  const std::string infeasible = qtree::testing::WriteFile(dir + "/i.json", "{\"sequence\": [\"target\"]}");
  const auto i = run(infeasible, dir + "/o3", "r_infeasible");
  EXPECT_EQ(i.exit_code, 2);
  EXPECT_NE(i.err.find("infeasible"), std::string::npos) << i.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o3"));
  const std::string good = qtree::testing::WriteFile(dir + "/g.json", "{\"sequence\": [\"B\"]}");
  EXPECT_EQ(run(good, "/nonexistent/dir/out", "r_unwritable").exit_code, 2);
  // no scratch folders left behind
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".qtree-render"), std::string::npos);
  }
}

}  // namespace
}  // namespace qtree::cli

namespace qtree::cli {
namespace {

TEST(Cli, SearchProvesTheOptimumAndIsByteIdentical) {
  const std::string args =
      "plan --synthetic " + DataPath("scenes/synthetic/paper_n10.yaml") + " --policy search --json";
  const auto a = RunQtree(args, "search_a");
  const auto b = RunQtree(args, "search_b");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(WithoutTiming(a.out), WithoutTiming(b.out));
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["sequence"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"O1", "O2", "O3", "O4", "T"}));
  EXPECT_TRUE(j["optimal"].get<bool>());
  EXPECT_TRUE(j["certificate"]["proven"].get<bool>());
  EXPECT_EQ(j["certificate"]["method"], "blocker_bound");
  EXPECT_EQ(j["oracle_calls"].get<int>(), 9);
  EXPECT_NE(a.err.find("search: done"), std::string::npos);  // progress on stderr
}

TEST(Cli, SearchWithoutAFeasibleSequenceExitsOne) {
  const std::string dir = TempDir("cli_search_nosol");
  const std::string path = qtree::testing::WriteFile(
      dir + "/s.yaml", "target: T\nobjects: [A]\naccess:\n  A: [[]]\n  T: []\n");
  const auto r = RunQtree("plan --synthetic " + path + " --policy search --json --quiet", "search_nosol");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["no_solution"].get<bool>());
  EXPECT_FALSE(j["found"].get<bool>());
}

// The motion layer as the oracle (planning and STPIK check): the search finds each scenario's
// optimum, as the exhaustive analysis does, in far fewer calls (the exhaustive analysis asks 83,
// 357, 199 and 5818 on scenario 1, the arc layouts and scenario 3), and proves it again under
// sound blockers alone (no monotonicity, which the motion layer does not guarantee): 7, 22, 19,
// 14, 18 and 10 calls (scenario 1, the arc layouts, scenarios 2 and 3, the kitchen).
TEST(Cli, SearchOnTheBundledScenariosProvesTheirChains) {
  struct Expected {
    const char* scene;
    std::vector<std::string> chain;
    int max_calls;
  };
  const std::vector<Expected> all = {
      {"scenario1", {"O3", "O5", "O4", "target"}, 10},
      {"arc_n10", {"O6", "O3", "O5", "O4", "target"}, 25},
      {"arc_n15", {"O7", "O6", "O3", "O5", "O4", "target"}, 25},
      {"scenario2", {"O9", "O7", "O5", "O1", "target"}, 20},
      {"scenario3", {"O2", "O5", "O11", "O7", "O14", "target"}, 25},  // meshes by their shape
      {"kitchen", {"beans", "jam", "salt", "glass"}, 15}};  // household meshes: two cans, a scanned can, a bottle
  for (const Expected& e : all) {
    const auto r = RunQtree("plan " + DataPath(std::string("scenes/") + e.scene + ".yaml") +
                                " --policy search --no-physics --json --quiet",
                            std::string("search_") + e.scene);
    ASSERT_EQ(r.exit_code, 0) << e.scene << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["sequence"].get<std::vector<std::string>>(), e.chain) << e.scene;
    EXPECT_TRUE(j["certificate"]["proven"].get<bool>()) << e.scene;
    EXPECT_EQ(j["certificate"]["method"], "sound_bound") << e.scene;
    EXPECT_EQ(j["certificate"]["assumptions"], nlohmann::json::array({"sound_blockers"})) << e.scene;
    EXPECT_FALSE(j["certificate"]["assumptions_by_construction"].get<bool>()) << e.scene;
    const auto& violations = j["certificate"]["violations"];
    // the proofs meet no answer that contradicts what they rest on (arc_n10's O10, refused after
    // O9 once relocated first, is no longer met since carries go round the base)
    EXPECT_TRUE(violations.empty()) << e.scene << ": " << violations;
    EXPECT_LE(j["oracle_calls"].get<int>(), e.max_calls) << e.scene;
    EXPECT_EQ(j["steps"].size(), e.chain.size()) << e.scene;  // where every object stood after each
  }
}

TEST(Cli, SynthGenerateWritesAUniqueOptimumAtTheLevelAsked) {
  const std::string dir = TempDir("cli_synth");
  const auto g = RunQtree("synth generate --objects 14 --level 5 --seed 3 -o " + dir + "/p.yaml", "synth");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_NE(g.err.find("draws"), std::string::npos) << g.err;
  const auto again = RunQtree("synth generate --objects 14 --level 5 --seed 3", "synth_again");
  EXPECT_EQ(again.out, Slurp(dir + "/p.yaml"));
  const auto a = RunQtree("analyze --synthetic " + dir + "/p.yaml --json", "synth_analyze");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["method"], "sets");
  EXPECT_EQ(j["optimal_level"].get<int>(), 5);
  EXPECT_EQ(j["optimal_sequences"].get<int>(), 1);
  EXPECT_GT(j["feasible_sequences"].get<double>(), 1.0);
  EXPECT_EQ(RunQtree("synth generate --objects 3 --level 9 --seed 1", "synth_bad").exit_code, 2);
}

}  // namespace
}  // namespace qtree::cli

namespace qtree::cli {
namespace {

// The regression inputs of the fuzz targets (tests/fuzz/regressions/): each refused with exit
// 2 and a message naming the file, never a crash or an internal error.
TEST(Cli, HostileInputsAreRefusedWithExitTwo) {
  const std::string dir = DataPath("tests/fuzz/regressions");
  const std::string out = TempDir("hostile");
  for (const auto& e : std::filesystem::directory_iterator(dir + "/scene_loader")) {
    const auto r = RunQtree("scene check " + e.path().string(), "hostile_scene");
    EXPECT_EQ(r.exit_code, 2) << e.path() << ": " << r.err.substr(0, 300);
    EXPECT_NE(r.err.find(e.path().string() + ":"), std::string::npos) << r.err.substr(0, 300);
  }
  for (const auto& e : std::filesystem::directory_iterator(dir + "/synthetic_loader")) {
    const auto r = RunQtree("plan --synthetic " + e.path().string() + " --policy search", "hostile_synthetic");
    EXPECT_EQ(r.exit_code, 2) << e.path() << ": " << r.err.substr(0, 300);
  }
  for (const auto& e : std::filesystem::directory_iterator(dir + "/plan_reader")) {
    const auto r = RunQtree("render " + DataPath("scenes/free_test.yaml") + " --plan " + e.path().string() +
                                " -o " + out + "/r",
                            "hostile_plan");
    EXPECT_EQ(r.exit_code, 2) << e.path() << ": " << r.err.substr(0, 300);
    EXPECT_FALSE(std::filesystem::exists(out + "/r"));
  }
  // an edited cache whose header does not match is not trusted: the plan is the real optimum
  const std::string cache = out + "/cache.json";
  std::filesystem::copy_file(dir + "/oracle_cache/edited.json", cache);
  const auto r = RunQtree("plan --synthetic " + DataPath("scenes/synthetic/paper_n5.yaml") +
                              " --policy search --json --quiet --cache " + cache,
                          "hostile_cache");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["sequence"].size(), 4u);
  // output over a device is refused before any work, the device left as it is
  EXPECT_EQ(RunQtree("plan --synthetic " + DataPath("scenes/synthetic/paper_n5.yaml") + " --out /dev/null",
                     "hostile_out")
                .exit_code,
            2);
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

}  // namespace
}  // namespace qtree::cli

namespace qtree::cli {
namespace {

// A cache whose header matches but whose answers were edited (the target free from the start)
// cannot make a wrong plan look right: the plan is asked again without it, and refused.
TEST(Cli, AnEditedCacheIsCaughtBeforeThePlanIsReported) {
  const std::string dir = TempDir("edited_cache");
  const std::string problem = DataPath("scenes/synthetic/paper_n5.yaml");
  const std::string cache = dir + "/cache.json";
  ASSERT_EQ(RunQtree("plan --synthetic " + problem + " --policy search --quiet --cache " + cache, "cache_a").exit_code, 0);
  nlohmann::json j = nlohmann::json::parse(Slurp(cache));
  for (auto& e : j["answers"]) {
    if (e["object"] == "T" && e["sequence"].empty()) {
      e["feasible"] = true;
      e["reason"] = "";
      e["blockers"] = nlohmann::json::array();
    }
  }
  qtree::testing::WriteFile(cache, j.dump());
  const auto r = RunQtree("plan --synthetic " + problem + " --policy search --json --quiet --cache " + cache, "cache_b");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(cache), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("edited"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());  // nothing reported
}

// --options FILE gives the same plan as the flags; a flag given overrides the file; a bad key is
// refused with its line and exit 2.
TEST(Cli, AnOptionsFileGivesWhatItsFlagsWould) {
  const std::string dir = TempDir("options_file");
  const std::string problem = DataPath("scenes/synthetic/paper_n5.yaml");
  const std::string opts = qtree::testing::WriteFile(dir + "/o.yaml", "policy: hlrnd\nseed: 5\nmax_episodes: 700\n");
  const auto by_flags = RunQtree("plan --synthetic " + problem + " --policy hlrnd --seed 5 --max-episodes 700 --json --quiet", "flags");
  const auto by_file = RunQtree("plan --synthetic " + problem + " --options " + opts + " --json --quiet", "file");
  ASSERT_EQ(by_flags.exit_code, 0) << by_flags.err;
  ASSERT_EQ(by_file.exit_code, 0) << by_file.err;
  auto untimed = [](const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    j.erase("timing");
    return j;
  };
  EXPECT_EQ(untimed(by_flags.out), untimed(by_file.out));
  EXPECT_EQ(untimed(by_file.out)["seed"], 5);
  const auto overridden = RunQtree("plan --synthetic " + problem + " --options " + opts + " --seed 6 --json --quiet", "over");
  EXPECT_EQ(untimed(overridden.out)["seed"], 6);
  EXPECT_EQ(untimed(overridden.out)["policy"], "hlrnd");
  const std::string bad = qtree::testing::WriteFile(dir + "/bad.yaml", "policy: heg\nsede: 5\n");
  const auto refused = RunQtree("plan --synthetic " + problem + " --options " + bad, "bad");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find(bad + ":2:1: unknown option 'sede'"), std::string::npos) << refused.err;
  EXPECT_TRUE(refused.out.empty());
  // a bad value is named as the caller wrote it: the file's key at its line, or the flag
  const std::string range = qtree::testing::WriteFile(dir + "/range.yaml", "policy: heg\nmax_episodes: 0\n");
  const auto in_file = RunQtree("plan --synthetic " + problem + " --options " + range, "range");
  EXPECT_EQ(in_file.exit_code, 2);
  EXPECT_NE(in_file.err.find(range + ":2:1: max_episodes: expected at least 1"), std::string::npos) << in_file.err;
  const auto by_flag = RunQtree("plan --synthetic " + problem + " --policy heg --max-episodes 0", "range_flag");
  EXPECT_EQ(by_flag.exit_code, 2);
  EXPECT_NE(by_flag.err.find("error: --max-episodes: expected at least 1"), std::string::npos) << by_flag.err;
}

}  // namespace
}  // namespace qtree::cli

namespace qtree {
namespace {

using qtree::testing::DataPath;
using qtree::testing::RunQtree;

// The check memo's budget comes from the environment: a bad value is bad input (exit 2, named),
// and no memo at all gives the same analysis as the default one.
TEST(Cli, TheCheckMemoBudgetIsReadFromTheEnvironment) {
  const std::string scene = DataPath("scenes/free_test.yaml");
  for (const char* bad : {"abc", "-1", "70000", "12MB", ""}) {
    ::setenv("QTREE_CHECK_MEMO_MB", bad, 1);
    const auto refused = RunQtree("scene analyze " + scene + " --kinematic --json", "memo_bad");
    ::unsetenv("QTREE_CHECK_MEMO_MB");
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_NE(refused.err.find("QTREE_CHECK_MEMO_MB: expected a whole number"), std::string::npos) << refused.err;
    EXPECT_TRUE(refused.out.empty()) << bad;
  }
  const auto with_memo = RunQtree("scene analyze " + scene + " --kinematic --json", "memo_on");
  ::setenv("QTREE_CHECK_MEMO_MB", "0", 1);
  const auto without = RunQtree("scene analyze " + scene + " --kinematic --json", "memo_off");
  ::unsetenv("QTREE_CHECK_MEMO_MB");
  ASSERT_EQ(with_memo.exit_code, 0) << with_memo.err;
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_EQ(with_memo.out, without.out);
  EXPECT_NE(with_memo.out.find("\"feasible_sequences\": 1"), std::string::npos) << with_memo.out;
}

}  // namespace
}  // namespace qtree
