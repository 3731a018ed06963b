// Tests for plan.
#include "api/plan.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <memory>

#include "api/analyze.h"
#include "api/bench.h"
#include "api/execute.h"
#include "common/error.h"
#include "test_util.h"

namespace qtree::api {
namespace {

using qtree::testing::DataPath;

// A scripted oracle: B needs A moved, the target needs B moved; counts its calls.
class ChainOracle : public taskplan::FeasibilityOracle {
 public:
  std::vector<std::string> Obstacles() const override { return {"A", "B", "C"}; }
  std::string Target() const override { return "T"; }
  std::string ContentHash() const override { return "chain"; }
  int asked = 0;

 protected:
  taskplan::Answer DoAsk(const taskplan::Sequence& done, const std::string& object) override {
    ++asked;
    auto moved = [&](const std::string& n) { return std::find(done.begin(), done.end(), n) != done.end(); };
    if (object == "B" && !moved("A")) return {false, "occluded", {{"A"}}};
    if (object == "T" && !moved("B")) return {false, "occluded", {{"B"}}};
    return {true, "", {}};
  }
};

TEST(Plan, TheSearchProvesTheOptimumOnAUserOracle) {
  auto oracle = std::make_shared<ChainOracle>();
  PlanOptions o;
  o.policy = "search";
  o.quiet = true;
  const PlanResult r = Plan(Problem::OfOracle(oracle, "chain"), o);
  EXPECT_EQ(r.sequence, (Sequence{"A", "B", "T"}));
  ASSERT_TRUE(r.optimal.has_value());
  EXPECT_TRUE(*r.optimal);
  EXPECT_EQ(r.oracle_calls, oracle->asked);
  // the blockers lead to A, B, T (T after nothing, B, B after nothing, A, then B after A and T
  // after both): proven under sound blockers alone with no other question
  EXPECT_EQ(r.oracle_calls, 5);
  EXPECT_EQ(r.source, "chain");
  EXPECT_EQ(r.outcome(), Outcome::kFound);
}

TEST(Plan, ATrainingOnASyntheticProblemIsJudgedAgainstTheCertifiedOptimum) {
  PlanOptions o;
  o.policy = "heg";
  o.seed = 3;
  o.quiet = true;
  const Problem p = Problem::LoadSynthetic(DataPath("scenes/synthetic/paper_n5.yaml"));
  const PlanResult a = Plan(p, o);
  const PlanResult b = Plan(p, o);
  EXPECT_EQ(a.optimum.size(), 4u);  // paper_n5: unique optimum at level 4
  EXPECT_TRUE(a.found);
  EXPECT_GT(a.episodes, 0);
  // the same problem, options and seed: the same JSON but for the wall time
  auto without_time = [](const PlanResult& r) {
    nlohmann::json j = nlohmann::json::parse(r.ToJson());
    j.erase("timing");
    return j.dump();
  };
  EXPECT_EQ(without_time(a), without_time(b));
}

TEST(Plan, BadOptionsAreRefusedBeforeAnyCall) {
  auto oracle = std::make_shared<ChainOracle>();
  PlanOptions o;
  o.policy = "greedy";
  EXPECT_THROW(Plan(Problem::OfOracle(oracle), o), InputError);
  EXPECT_EQ(oracle->asked, 0);
  EXPECT_THROW(Problem::OfOracle(nullptr), InputError);
}

TEST(Analyze, CountsTheSequencesOfASyntheticProblem) {
  PlanOptions o;
  o.quiet = true;
  const AnalysisResult r = Analyze(Problem::LoadSynthetic(DataPath("scenes/synthetic/paper_n5.yaml")), o);
  EXPECT_EQ(r.method, "sets");
  EXPECT_EQ(r.optimal_level, 4);
  ASSERT_TRUE(r.feasible_sequences.has_value());
  EXPECT_EQ(static_cast<int>(*r.feasible_sequences), 10);  // xi = 10 of xi_t = 325
  EXPECT_DOUBLE_EQ(r.xi_t, 325.0);
}

}  // namespace
}  // namespace qtree::api

namespace qtree::api {
namespace {

// --tree: the Q-Tree after training as DOT (and through Graphviz as SVG): Eq. 19's branch is
// the green one, refused edges carry their blockers, deeper nodes are counted.
TEST(Plan, TheTreePictureShowsTheLearnedBranchAndTheRefusals) {
  const std::string dir = qtree::testing::TempDir("tree");
  PlanOptions o;
  o.policy = "heg";
  o.quiet = true;
  o.tree = dir + "/tree.dot";
  o.tree_depth = 2;
  const PlanResult r = Plan(Problem::LoadSynthetic(DataPath("scenes/synthetic/paper_n5.yaml")), o);
  const std::string dot = qtree::testing::ReadFile(o.tree);
  ASSERT_EQ(dot.rfind("digraph qtree {", 0), 0u);
  size_t bold = 0;
  for (size_t at = dot.find("penwidth=3"); at != std::string::npos; at = dot.find("penwidth=3", at + 1)) ++bold;
  EXPECT_EQ(bold, 2u);  // the first two levels of Eq. 19's branch
  EXPECT_NE(dot.find("label=\"" + r.sequence[0] + "\", color=darkgreen"), std::string::npos);
  EXPECT_NE(dot.find("occluded\\nuntil "), std::string::npos);
  EXPECT_NE(dot.find("deeper or further nodes not drawn"), std::string::npos);
  // the search's questions, through dot into SVG
  o.policy = "search";
  o.tree = dir + "/search.svg";
  Plan(Problem::LoadSynthetic(DataPath("scenes/synthetic/paper_n5.yaml")), o);
  const std::string svg = qtree::testing::ReadFile(o.tree);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("O1"), std::string::npos);
  o.tree = dir + "/tree.txt";
  EXPECT_THROW(Plan(Problem::LoadSynthetic(DataPath("scenes/synthetic/paper_n5.yaml")), o), InputError);
}

}  // namespace
}  // namespace qtree::api

namespace qtree::api {
namespace {

// The target stands right behind A and waits for it; every approach to A passes the target.
class CycleOracle : public taskplan::FeasibilityOracle {
 public:
  std::vector<std::string> Obstacles() const override { return {"A", "B"}; }
  std::string Target() const override { return "T"; }
  std::string ContentHash() const override { return "cycle"; }

 protected:
  taskplan::Answer DoAsk(const taskplan::Sequence&, const std::string& object) override {
    if (object == "T") return {false, "occluded", {{"A"}}};
    if (object == "A") return {false, "occluded", {{"T"}}};
    return {true, "", {}};
  }
};

TEST(Plan, AProvenNoNamesTheCycleAndWhatToMoveByHand) {
  PlanOptions o;
  o.quiet = true;
  const PlanResult r = Plan(Problem::OfOracle(std::make_shared<CycleOracle>(), "cycle"), o);
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.no_solution);
  ASSERT_TRUE(r.explanation.found);
  ASSERT_EQ(r.explanation.requirements.size(), 2u);
  EXPECT_EQ(r.explanation.requirements[0].object, "T");
  EXPECT_EQ(r.explanation.requirements[1].object, "A");
  EXPECT_EQ(r.explanation.by_hand, (std::vector<std::string>{"A"}));
  EXPECT_NE(r.ToText().find("  A waits for T\n"), std::string::npos) << r.ToText();
  EXPECT_NE(r.ToText().find("move by hand to break it: A"), std::string::npos);
  const auto j = nlohmann::json::parse(r.ToJson());
  EXPECT_EQ(j["no_solution_explanation"]["move_by_hand"], nlohmann::json::array({"A"}));
}

}  // namespace
}  // namespace qtree::api

namespace qtree::api {
namespace {

// free_test with `from` replaced by `to` and `extra` lines added, as a scene file.
Scene FreeTestWith(const std::string& tag, const std::string& from, const std::string& to, const std::string& extra) {
  std::string text = qtree::testing::ReadText(qtree::testing::DataPath("scenes/free_test.yaml"));
  if (!from.empty()) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return Scene::Load(qtree::testing::WriteFile(qtree::testing::TempDir(tag) + "/" + tag + ".yaml", text + extra));
}

PlanOptions Quiet(int robust) {
  PlanOptions o;
  o.policy = "search";
  o.quiet = true;
  o.robust = robust;
  return o;
}

// The plan executed again in perturbed worlds: each move counted in every world that reached it,
// the same counts and worst margins for the same seeds, and no "robust" in the JSON without it.
TEST(RobustPlan, EachMoveIsCountedInThePerturbedWorldsThatReachedIt) {
  const Scene scene = Scene::Load(qtree::testing::DataPath("scenes/free_test.yaml"));
  const PlanResult r = Plan(Problem::OfScene(scene), Quiet(2));
  ASSERT_EQ(r.sequence, (Sequence{"B", "target"}));
  EXPECT_EQ(r.robust_worlds, 2);
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].robust_worlds, 2);
  EXPECT_EQ(r.steps[1].robust_worlds, r.steps[0].robust_held);  // reached where the move before held
  EXPECT_EQ(r.robust_plan_held, r.steps[1].robust_held);
  for (const PlanStep& s : r.steps) {
    EXPECT_EQ(static_cast<int>(s.robust_failures.size()), s.robust_worlds - s.robust_held);
    EXPECT_FALSE(s.robust_worst.empty());
  }
  const nlohmann::json j = nlohmann::json::parse(r.ToJson());
  EXPECT_EQ(j["robust"]["worlds"], 2);
  EXPECT_EQ(j["steps"][0]["robust"]["worlds"], 2);
  // the same worlds again: the same verdicts and margins
  const PlanResult again = Plan(Problem::OfScene(scene), Quiet(2));
  EXPECT_EQ(nlohmann::json::parse(again.ToJson())["steps"], j["steps"]);
  const nlohmann::json plain = nlohmann::json::parse(Plan(Problem::OfScene(scene), Quiet(0)).ToJson());
  EXPECT_FALSE(plain.contains("robust"));
  EXPECT_FALSE(plain["steps"][0].contains("robust"));
}

// A heavy box taken near the arm's limit: in worlds where it weighs up to three times the file's
// the simulated arm loses its path; each refusal says in which world, why and what broke.
TEST(RobustPlan, AMoveRefusedInAPerturbedWorldCarriesItsReason) {
  const Scene scene = FreeTestWith("heavy", "position: [0.67, 0.0], mass: 0.3}", "position: [0.67, 0.0], mass: 1.0, friction: 0.1}",
                                   "uncertainty:\n  friction: [0.3, 1.0]\n  mass: [0.8, 3.0]\n");
  const PlanResult r = Plan(Problem::OfScene(scene), Quiet(4));
  ASSERT_EQ(r.sequence, (Sequence{"B", "target"}));  // in the file's world the plan holds
  ASSERT_EQ(r.steps.size(), 2u);
  const PlanStep& b = r.steps[0];
  EXPECT_EQ(b.robust_worlds, 4);
  EXPECT_LT(b.robust_held, 4);
  ASSERT_FALSE(b.robust_failures.empty());
  for (const std::string& f : b.robust_failures) {
    EXPECT_EQ(f.rfind("world ", 0), 0u) << f;
    EXPECT_NE(f.find("(physics)"), std::string::npos) << f;
    EXPECT_NE(f.find(" against "), std::string::npos) << f;  // the margin past its limit
  }
  EXPECT_LT(r.robust_plan_held, 4);
  EXPECT_NE(r.ToText().find("B refused in world "), std::string::npos);
}

// scenes/fragile.yaml: the nominal optimum's first move holds in too few perturbed worlds; with
// min_success it is refused as fragile, named, and the plan found instead is longer, proven, and
// holds in more of the same worlds than the nominal one.
TEST(RobustPlan, AFragileMoveIsRefusedAndPlannedAroundWithMinSuccess) {
  const Scene scene = Scene::Load(qtree::testing::DataPath("scenes/fragile.yaml"));
  const PlanResult nominal = Plan(Problem::OfScene(scene), Quiet(6));
  EXPECT_EQ(nominal.sequence, (Sequence{"B", "target"}));
  EXPECT_LT(nominal.robust_plan_held, 6);
  PlanOptions o = Quiet(6);
  o.min_success = 0.9;
  const PlanResult robust = Plan(Problem::OfScene(scene), o);
  EXPECT_EQ(robust.sequence, (Sequence{"N", "B", "target"}));
  EXPECT_TRUE(robust.optimal.value_or(false));
  EXPECT_TRUE(robust.certificate.proven);
  ASSERT_FALSE(robust.physics_refusals.empty());
  EXPECT_EQ(robust.physics_refusals.front().object, "B");
  EXPECT_TRUE(robust.physics_refusals.front().prefix.empty());
  EXPECT_EQ(robust.physics_refusals.front().reason, "fragile");
  EXPECT_NE(robust.ToText().find("refused in physics: B after nothing (fragile)"), std::string::npos);
  bool assumed = false;
  for (const std::string& a : robust.certificate.assumptions) assumed = assumed || a.find("perturbed_worlds") != std::string::npos;
  EXPECT_TRUE(assumed);
  for (const PlanStep& step : robust.steps) EXPECT_GE(step.robust_held, 0.9 * step.robust_worlds) << step.object;
  EXPECT_GT(robust.robust_plan_held, nominal.robust_plan_held);
}

// min_success without the worlds, or off the lazy proof, is refused as an option.
TEST(RobustPlan, MinSuccessNeedsPerturbedWorlds) {
  PlanOptions o = Quiet(0);
  o.min_success = 0.9;
  EXPECT_THROW(o.Validate(), OptionError);
  o.robust = 3;
  o.Validate();
  o.min_success = 1.5;
  EXPECT_THROW(o.Validate(), OptionError);
}

// Execution that watches: in scenes/fragile.yaml's world 2 the plan's first move, B, is refused
// (N stands in the fingers' way there); the table observed becomes a scene, the new plan moves N
// first and the target reaches its place. The record says so, the same for the same world.
TEST(Execute, AMoveRefusedInRealityIsRecoveredByAReplan) {
  const Scene scene = Scene::Load(qtree::testing::DataPath("scenes/fragile.yaml"));
  ExecuteOptions o;
  o.world_seed = 2;
  o.quiet = true;
  const ExecutionRecord r = Execute(scene, o);
  EXPECT_TRUE(r.reached) << r.ToText();
  ASSERT_EQ(r.plans.size(), 2u);
  EXPECT_EQ(r.plans[0], (Sequence{"B", "target"}));
  EXPECT_EQ(r.plans[1], (Sequence{"N", "B", "target"}));
  ASSERT_EQ(r.moves.size(), 4u);
  EXPECT_FALSE(r.moves[0].held);
  EXPECT_EQ(r.moves[0].reason, "occluded");
  ASSERT_FALSE(r.moves[0].deviations.empty());
  EXPECT_EQ(r.moves[0].deviations.front(), "refused in reality: occluded");
  for (size_t k = 1; k < r.moves.size(); ++k) {
    EXPECT_TRUE(r.moves[k].held) << r.moves[k].object;
    EXPECT_EQ(r.moves[k].plan, 1);
    EXPECT_TRUE(r.moves[k].deviations.empty()) << r.moves[k].object;
  }
  const nlohmann::json j = nlohmann::json::parse(r.ToJson());
  EXPECT_EQ(j["replans"], 1);
  EXPECT_EQ(j["reached"], true);
  // with no perturbation the reality is the file's world: the first plan runs as planned
  o.reality = 0.0;
  const ExecutionRecord nominal = Execute(scene, o);
  EXPECT_TRUE(nominal.reached);
  EXPECT_EQ(nominal.plans.size(), 1u);
  o.reality = -1.0;
  EXPECT_THROW(Execute(scene, o), OptionError);
}

TEST(Execute, TheRobustPlanOpenLoopReachesWhereTheNominalOneDoesNot) {
  const Scene scene = Scene::Load(qtree::testing::DataPath("scenes/fragile.yaml"));
  ExecuteOptions o;
  o.world_seed = 2;
  o.max_replans = 0;  // open loop
  o.quiet = true;
  const ExecutionRecord nominal = Execute(scene, o);
  EXPECT_FALSE(nominal.reached);
  ASSERT_EQ(nominal.moves.size(), 1u);
  EXPECT_FALSE(nominal.moves[0].held);  // B, as planned on the file's world, refused in this one
  EXPECT_EQ(nominal.stopped, "the table deviated from the plan (open loop: no replan)");
  // judged in 3 worlds of the believed table, B first is fragile: N goes before it
  o.robust = 3;
  o.min_success = 0.9;
  const ExecutionRecord robust = Execute(scene, o);
  EXPECT_TRUE(robust.reached) << robust.ToText();
  ASSERT_EQ(robust.plans.size(), 1u);
  EXPECT_EQ(robust.plans[0], (Sequence{"N", "B", "target"}));
  const nlohmann::json j = nlohmann::json::parse(robust.ToJson());
  EXPECT_EQ(j["robust"]["worlds"], 3);
  EXPECT_FALSE(nlohmann::json::parse(nominal.ToJson()).contains("robust"));
  o.robust = 0;
  EXPECT_THROW(Execute(scene, o), OptionError);  // min_success without worlds
}

}  // namespace
}  // namespace qtree::api
