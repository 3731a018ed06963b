// Tests for lazy_search.
#include "taskplan/lazy_search.h"

#include "taskplan/compare.h"
#include "taskplan/exact_solver.h"
#include "taskplan/gated_oracle.h"
#include "taskplan/robust_gate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

namespace qtree::taskplan {
namespace {

// A scripted oracle: each object needs every object of one of its alternatives relocated
// first (no entry: always free); counts its calls.
class RuleOracle : public FeasibilityOracle {
 public:
  explicit RuleOracle(std::map<std::string, std::vector<std::vector<std::string>>> needs) : needs_(std::move(needs)) {}
  std::vector<std::string> Obstacles() const override { return {"A", "B", "C", "D"}; }
  std::string Target() const override { return "T"; }
  std::string ContentHash() const override { return "rules"; }

 protected:
  Answer DoAsk(const Sequence& done, const std::string& object) override {
    auto it = needs_.find(object);
    if (it == needs_.end()) return {true, "", {}};
    const std::set<std::string> moved(done.begin(), done.end());
    std::vector<std::vector<std::string>> open;
    for (const auto& alternative : it->second) {
      std::vector<std::string> missing;
      for (const std::string& n : alternative) {
        if (moved.count(n) == 0) missing.push_back(n);
      }
      if (missing.empty()) return {true, "", {}};
      open.push_back(missing);
    }
    return {false, "occluded", open};
  }

 private:
  std::map<std::string, std::vector<std::vector<std::string>>> needs_;
};

TEST(LazySearch, AgreeingOraclesVerifyThePlanWithOneExpensiveCallPerMove) {
  RuleOracle cheap({{"T", {{"A"}}}, {"A", {{"B"}}}}), expensive({{"T", {{"A"}}}, {"A", {{"B"}}}});
  const LazyResult r = LazySearch(&cheap, &expensive, {});
  EXPECT_EQ(r.sequence, (Sequence{"B", "A", "T"}));
  EXPECT_TRUE(r.found);
  EXPECT_TRUE(r.proven);
  EXPECT_TRUE(r.refusals.empty());
  EXPECT_EQ(r.verifications, 1);
  EXPECT_EQ(r.expensive_calls, 3);  // the level: each move once, after exactly its prefix
  EXPECT_EQ(r.audit_calls, 2);      // the target after {} and after {B}: refused
  EXPECT_GT(r.cheap_calls, r.expensive_calls);
  EXPECT_EQ(r.assumptions.back(), kRelaxationAssumption);
}

TEST(LazySearch, AnExpensiveRefusalGoesBackAsKnowledgeAndThePlanChanges) {
  // physics also needs C gone before the target (a slip near it, say): the cheap layer did not know
  RuleOracle cheap({{"T", {{"A"}}}}), expensive({{"T", {{"A", "C"}}}});
  const LazyResult r = LazySearch(&cheap, &expensive, {});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.sequence.size(), 3u);
  EXPECT_EQ(r.sequence.back(), "T");
  EXPECT_TRUE(std::is_permutation(r.sequence.begin(), r.sequence.end() - 1, Sequence{"A", "C"}.begin()));
  ASSERT_EQ(r.refusals.size(), 1u);
  EXPECT_EQ(r.refusals[0].prefix, (Sequence{"A"}));
  EXPECT_EQ(r.refusals[0].object, "T");
  EXPECT_EQ(r.refusals[0].answer.blockers, (std::vector<std::vector<std::string>>{{"C"}}));
  EXPECT_EQ(r.verifications, 2);
  EXPECT_TRUE(r.proven);
  // physics calls: the optimum's level plus the refusal met (A and T, then C and T after A)
  EXPECT_EQ(r.expensive_calls, static_cast<int>(r.sequence.size()) + 1);
}

TEST(LazySearch, EachVerifiedMoveIsHeardWithItsCandidateInOrder) {
  RuleOracle cheap({{"T", {{"A"}}}}), expensive({{"T", {{"A", "C"}}}});
  LazyOptions options;
  std::vector<std::pair<Sequence, size_t>> heard;
  options.on_verified = [&](const Sequence& candidate, size_t verified) { heard.push_back({candidate, verified}); };
  const LazyResult r = LazySearch(&cheap, &expensive, options);
  ASSERT_TRUE(r.found);
  // the first candidate A -> T: A verified, the target refused; then the plan, move by move
  ASSERT_EQ(heard.size(), 1u + r.sequence.size());
  EXPECT_EQ(heard[0], (std::pair<Sequence, size_t>{{"A", "T"}, 1}));
  for (size_t k = 0; k < r.sequence.size(); ++k) EXPECT_EQ(heard[1 + k], (std::pair<Sequence, size_t>{r.sequence, k + 1}));
}

TEST(LazySearch, ACheapRefusalOfWhatPhysicsAllowsIsReportedUnproven) {
  // the cheap layer wants B gone too; physics takes the target after A alone
  RuleOracle cheap({{"T", {{"A", "B"}}}}), expensive({{"T", {{"A"}}}});
  const LazyResult r = LazySearch(&cheap, &expensive, {});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.sequence.size(), 3u);  // verified in physics, but longer than it needs to be
  EXPECT_FALSE(r.proven);
  ASSERT_EQ(r.contradictions.size(), 1u);
  EXPECT_EQ(r.contradictions[0].prefix, (Sequence{r.sequence[0]}));
  EXPECT_EQ(r.contradictions[0].prefix[0], "A");
}

TEST(LazySearch, NoSequenceOnTheCheapLayerEndsWithoutAnExpensiveCall) {
  using Needs = std::map<std::string, std::vector<std::vector<std::string>>>;
  RuleOracle cheap(Needs{{"T", {}}}), expensive(Needs{});  // the cheap layer: the target never
  const LazyResult r = LazySearch(&cheap, &expensive, {});
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.search.no_solution);
  EXPECT_EQ(r.expensive_calls, 0);
}

}  // namespace
}  // namespace qtree::taskplan

namespace qtree::taskplan {
namespace {

TEST(CompareOracles, SortsTheDisagreementsByKind) {
  using Needs = std::map<std::string, std::vector<std::vector<std::string>>>;
  // the cheap layer lets B go at once (physics: only after A) and wants C gone before the
  // target (physics: not)
  RuleOracle cheap(Needs{{"T", {{"A", "C"}}}}), expensive(Needs{{"T", {{"A"}}}, {"B", {{"A"}}}});
  const Comparison c = CompareOracles(&cheap, &expensive);
  EXPECT_GT(c.questions, 0);
  EXPECT_EQ(c.compared + c.prefix_unreached, c.questions);
  EXPECT_EQ(c.agree + static_cast<int>(c.cheap_yes_expensive_no.size() + c.cheap_no_expensive_yes.size()), c.compared);
  ASSERT_FALSE(c.cheap_yes_expensive_no.empty());
  EXPECT_EQ(c.cheap_yes_expensive_no[0].object, "B");
  EXPECT_TRUE(c.cheap_yes_expensive_no[0].prefix.empty());
  ASSERT_FALSE(c.cheap_no_expensive_yes.empty());
  for (const Disagreement& d : c.cheap_no_expensive_yes) {
    EXPECT_EQ(d.object, "T");
    EXPECT_TRUE(std::find(d.prefix.begin(), d.prefix.end(), "A") != d.prefix.end());
  }
  // the same oracle twice: no disagreement
  RuleOracle same(Needs{{"T", {{"A", "C"}}}});
  std::vector<CompareProgress> seen;
  const Comparison none = CompareOracles(&cheap, &same, 1000, [&](const CompareProgress& p) { seen.push_back(p); });
  EXPECT_EQ(none.agree, none.compared);
  EXPECT_EQ(none.prefix_unreached, 0);
  // progress: the cheap analysis's questions as they come, then the expensive one's by batch,
  // ending at the comparison's own counts
  ASSERT_GE(seen.size(), 2u);
  EXPECT_FALSE(seen.front().cheap_done);
  EXPECT_TRUE(seen.back().cheap_done);
  EXPECT_EQ(seen.back().questions, none.questions);
  EXPECT_EQ(seen.back().compared, none.compared);
  EXPECT_EQ(seen.back().agree, none.agree);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].compared, seen[i - 1].compared);
}

TEST(GatedOracle, AsksTheExpensiveOracleOnlyWhatTheCheapOneAllows) {
  using Needs = std::map<std::string, std::vector<std::vector<std::string>>>;
  // physics also needs C gone before the target
  RuleOracle cheap(Needs{{"T", {{"A"}}}}), expensive(Needs{{"T", {{"A", "C"}}}});
  GatedOracle gated(&cheap, &expensive);
  const Answer first = gated.Ask({}, "T");  // the cheap refusal is the answer
  EXPECT_FALSE(first.feasible);
  EXPECT_EQ(first.reason, "occluded");
  EXPECT_EQ(first.blockers, (std::vector<std::vector<std::string>>{{"A"}}));
  EXPECT_EQ(expensive.computed_calls(), 0);
  const Answer second = gated.Ask({"A"}, "T");  // allowed cheaply: physics decides
  EXPECT_FALSE(second.feasible);
  EXPECT_EQ(second.blockers, (std::vector<std::vector<std::string>>{{"C"}}));
  const std::vector<Answer> batch = gated.AskMany({{{"A", "C"}, "T"}, {{}, "B"}, {{"B"}, "T"}});
  EXPECT_TRUE(batch[0].feasible);
  EXPECT_TRUE(batch[1].feasible);
  EXPECT_FALSE(batch[2].feasible);
  EXPECT_EQ(gated.cheap_refusals(), 2);
  EXPECT_EQ(gated.expensive_asked(), 3);
  EXPECT_EQ(expensive.computed_calls(), 3);
  EXPECT_EQ(gated.cheap_unreached(), 0);
}

// Moves judged in several worlds: refused as fragile where too few worlds allow them, the other
// objects not yet moved each a blocker; the lazy search then plans around the fragile move.
TEST(RobustGate, RefusesAsFragileWhatTooFewWorldsAllowAndTheSearchPlansAroundIt) {
  using Needs = std::map<std::string, std::vector<std::vector<std::string>>>;
  // nominally the target needs A or B and C gone; in two of three worlds A needs D gone first
  RuleOracle nominal(Needs{{"T", {{"A"}, {"B", "C"}}}});
  RuleOracle easy(Needs{{"T", {{"A"}, {"B", "C"}}}}), hard1(Needs{{"T", {{"A"}, {"B", "C"}}}, {"A", {{"D"}}}}),
      hard2(Needs{{"T", {{"A"}, {"B", "C"}}}, {"A", {{"D"}}}});
  RobustGate gate(&nominal, {&easy, &hard1, &hard2}, 0.5);
  const Answer a = gate.Ask({}, "A");
  EXPECT_FALSE(a.feasible);
  EXPECT_EQ(a.reason, kFragile);
  EXPECT_EQ(a.blockers, (std::vector<std::vector<std::string>>{{"B"}, {"C"}, {"D"}}));
  EXPECT_TRUE(gate.Ask({"D"}, "A").feasible);  // all three worlds allow it once D is gone
  EXPECT_FALSE(gate.Ask({}, "T").feasible);    // the nominal refusal is the answer
  EXPECT_EQ(gate.Ask({}, "T").reason, "occluded");
  EXPECT_EQ(gate.fragile(), 1);
  RobustGate lenient(&nominal, {&easy, &hard1, &hard2}, 0.3);
  EXPECT_TRUE(lenient.Ask({}, "A").feasible);  // 1 of 3 is enough at 0.3
  // planned through the gate: A first is fragile, so B and C (or D and A) go before the target
  RuleOracle cheap(Needs{{"T", {{"A"}, {"B", "C"}}}});
  RobustGate verifier(&nominal, {&easy, &hard1, &hard2}, 0.9);
  const LazyResult r = LazySearch(&cheap, &verifier, {});
  EXPECT_TRUE(r.found);
  EXPECT_TRUE(r.proven);
  EXPECT_EQ(r.sequence.size(), 3u);
  EXPECT_EQ(r.sequence.back(), "T");
  ASSERT_FALSE(r.refusals.empty());
  EXPECT_EQ(r.refusals.front().object, "A");
  EXPECT_EQ(r.refusals.front().answer.reason, kFragile);
}

TEST(GatedOracle, AnAnalysisThroughItCountsAsTheExpensiveOneWithFewerExpensiveCalls) {
  using Needs = std::map<std::string, std::vector<std::vector<std::string>>>;
  const Needs rules{{"T", {{"A"}, {"B", "C", "D"}}}, {"A", {{"D"}}}};
  RuleOracle cheap(rules), expensive(rules), alone(rules);
  GatedOracle gated(&cheap, &expensive);
  const ScenarioAnalysis through = AnalyzeExhaustive(&gated);
  const ScenarioAnalysis direct = AnalyzeExhaustive(&alone);
  EXPECT_EQ(through.optimal, direct.optimal);
  EXPECT_EQ(through.optimal, (Sequence{"D", "A", "T"}));
  EXPECT_EQ(through.optimal_count, direct.optimal_count);
  EXPECT_EQ(through.feasible_count, direct.feasible_count);
  EXPECT_EQ(through.oracle_calls, direct.oracle_calls);
  EXPECT_EQ(gated.cheap_refusals() + gated.expensive_asked(), direct.oracle_calls);
  EXPECT_EQ(expensive.computed_calls(), gated.expensive_asked());
  EXPECT_LT(expensive.computed_calls(), alone.computed_calls());
}

// Refuses every question behind a prefix holding `unreached` as a prefix it cannot replay.
class UnreachingOracle : public RuleOracle {
 public:
  explicit UnreachingOracle(std::string unreached) : RuleOracle({}), unreached_(std::move(unreached)) {}

 protected:
  Answer DoAsk(const Sequence& done, const std::string& object) override {
    if (std::find(done.begin(), done.end(), unreached_) != done.end()) return {false, kPrefixInfeasible, {}};
    return RuleOracle::DoAsk(done, object);
  }

 private:
  std::string unreached_;
};

TEST(GatedOracle, APrefixTheCheapOracleCannotReplayGoesToTheExpensiveOne) {
  using Needs = std::map<std::string, std::vector<std::vector<std::string>>>;
  UnreachingOracle cheap("B");
  RuleOracle expensive(Needs{{"T", {{"A"}}}});
  GatedOracle gated(&cheap, &expensive);
  EXPECT_FALSE(gated.Ask({"B"}, "T").feasible);  // physics's answer: A is still there
  EXPECT_EQ(gated.Ask({"B"}, "T").reason, "occluded");
  EXPECT_TRUE(gated.Ask({"B", "A"}, "T").feasible);
  EXPECT_EQ(gated.cheap_unreached(), 2);
  EXPECT_EQ(gated.cheap_refusals(), 0);
}

}  // namespace
}  // namespace qtree::taskplan

namespace qtree::taskplan {
namespace {

TEST(LazyTrain, ATrainingExploresCheaplyAndItsSequenceIsVerifiedOrRetrained) {
  using Needs = std::map<std::string, std::vector<std::vector<std::string>>>;
  QTreeOptions o;
  o.policy = Policy::kHeg;
  o.seed = 3;
  // agreeing layers: one training, the level's moves executed
  RuleOracle cheap(Needs{{"T", {{"A"}}}}), expensive(Needs{{"T", {{"A"}}}});
  const LazyTraining a = LazyTrain(&cheap, &expensive, o);
  ASSERT_TRUE(a.verified);
  EXPECT_EQ(a.training.sequence, (Sequence{"A", "T"}));
  EXPECT_EQ(a.trainings, 1);
  EXPECT_EQ(a.expensive_calls, 2);
  EXPECT_GT(a.cheap_calls, a.expensive_calls);
  // physics also wants C gone first: each refusal goes back for its exact prefix only (a Q-Tree
  // draws no blockers from it), so trainings go on until the extracted sequence holds C
  RuleOracle cheap2(Needs{{"T", {{"A"}}}}), expensive2(Needs{{"T", {{"A", "C"}}}});
  const LazyTraining b = LazyTrain(&cheap2, &expensive2, o);
  ASSERT_TRUE(b.verified);
  EXPECT_EQ(b.trainings, static_cast<int>(b.refusals.size()) + 1);
  ASSERT_GE(b.refusals.size(), 1u);
  for (const LazyRefusal& x : b.refusals) EXPECT_EQ(x.object, "T");
  EXPECT_EQ(b.training.sequence.size(), 3u);
  EXPECT_NE(std::find(b.training.sequence.begin(), b.training.sequence.end(), "C"), b.training.sequence.end());
}

}  // namespace
}  // namespace qtree::taskplan
