// Tests for blocker_search.
#include "taskplan/blocker_search.h"
#include "taskplan/explain.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "taskplan/blocker_knowledge.h"
#include "taskplan/set_count.h"
#include "taskplan/synthetic_generator.h"
#include "taskplan/synthetic_oracle.h"
#include "test_util.h"

namespace qtree::taskplan {
namespace {

SyntheticOracle Paper(int n) {
  return SyntheticOracle::FromFile(
      qtree::testing::DataPath("scenes/synthetic/paper_n" + std::to_string(n) + ".yaml"));
}

// An oracle answering from a script keyed by "prefix|object" (names joined by spaces), which
// counts the calls that reach it; a question off the script fails the test.
class ScriptedOracle : public FeasibilityOracle {
 public:
  // `guaranteed`: the script satisfies monotonicity and sound blockers by construction.
  ScriptedOracle(std::vector<std::string> obstacles, std::map<std::string, Answer> script,
                 bool guaranteed = false)
      : obstacles_(std::move(obstacles)), script_(std::move(script)), guaranteed_(guaranteed) {}
  bool AssumptionsByConstruction() const override { return guaranteed_; }
  std::vector<std::string> Obstacles() const override { return obstacles_; }
  std::string Target() const override { return "T"; }
  std::string ContentHash() const override { return "scripted"; }
  int calls = 0;

  static std::string Key(const Sequence& s, const std::string& object) {
    std::string k;
    for (const std::string& x : s) k += (k.empty() ? "" : " ") + x;
    return k + "|" + object;
  }
  bool Scripted(const Sequence& s, const std::string& object) const {
    return script_.count(Key(s, object)) != 0;
  }

 protected:
  Answer DoAsk(const Sequence& s, const std::string& object) override {
    ++calls;
    auto it = script_.find(Key(s, object));
    if (it == script_.end()) {
      ADD_FAILURE() << "question off the script: " << Key(s, object);
      return Answer{false, "off_script", {}};
    }
    return it->second;
  }

 private:
  std::vector<std::string> obstacles_;
  std::map<std::string, Answer> script_;
  bool guaranteed_ = false;
};

Answer Yes() { return Answer{true, "", {}}; }
Answer No(std::vector<std::vector<std::string>> blockers) { return Answer{false, "occluded", std::move(blockers)}; }

TEST(BlockerSearch, ProvesThePaperShapedOptimaInAFewCalls) {
  const std::map<int, std::pair<int, int>> expected = {{5, {4, 7}}, {10, {5, 9}}, {15, {6, 12}}};
  for (const auto& [n, level_calls] : expected) {
    SyntheticOracle oracle = Paper(n);
    const SearchResult r = BlockerSearch(&oracle, SearchOptions{});
    ASSERT_TRUE(r.found) << n;
    EXPECT_EQ(static_cast<int>(r.sequence.size()), level_calls.first) << n;
    EXPECT_EQ(r.sequence.back(), "T");
    EXPECT_EQ(r.sequence.front(), "O1");
    EXPECT_TRUE(r.certificate.proven);
    EXPECT_EQ(r.certificate.method, "blocker_bound");
    EXPECT_TRUE(r.certificate.assumptions_by_construction);
    EXPECT_TRUE(r.certificate.violations.empty());
    EXPECT_EQ(r.oracle_calls, level_calls.second) << n;
    EXPECT_EQ(oracle.computed_calls(), level_calls.second) << n;
  }
}

TEST(BlockerSearch, TinyProblemAsksEachQuestionOnce) {
  ScriptedOracle o({"A", "B"}, {{"|T", No({{"A"}})}, {"|A", Yes()}, {"A|T", Yes()}}, true);
  const SearchResult r = BlockerSearch(&o, SearchOptions{});
  EXPECT_EQ(r.sequence, (Sequence{"A", "T"}));
  EXPECT_TRUE(r.certificate.proven);
  EXPECT_EQ(r.certificate.method, "blocker_bound");
  EXPECT_EQ(o.calls, 3);  // B is named by no blocker: never asked
  EXPECT_EQ(r.oracle_calls, 3);
}

// Without the guarantee (as with the motion layer) the bound must not rest on monotonicity: it
// is proven again under soundness alone, where a refusal after S says nothing of smaller sets.
TEST(BlockerSearch, WithoutTheGuaranteeTheBoundIsProvenUnderSoundnessAlone) {
  ScriptedOracle o({"A", "B"}, {{"|T", No({{"A"}})}, {"|A", Yes()}, {"A|T", Yes()}});
  const SearchResult r = BlockerSearch(&o, SearchOptions{});
  EXPECT_EQ(r.sequence, (Sequence{"A", "T"}));
  EXPECT_TRUE(r.certificate.proven);
  EXPECT_EQ(r.certificate.method, "sound_bound");
  EXPECT_EQ(r.certificate.assumptions, (std::vector<std::string>{"sound_blockers"}));
  EXPECT_EQ(o.calls, 3);
  // and without the check, the blockers' bound under both assumptions
  ScriptedOracle again({"A", "B"}, {{"|T", No({{"A"}})}, {"|A", Yes()}, {"A|T", Yes()}});
  SearchOptions options;
  options.check_bound = false;
  const SearchResult unchecked = BlockerSearch(&again, options);
  EXPECT_EQ(unchecked.certificate.method, "blocker_bound");
  EXPECT_EQ(unchecked.certificate.assumptions, (std::vector<std::string>{"monotone", "sound_blockers"}));
  EXPECT_EQ(again.calls, 3);
}

// T waits for A at the start and, once A moved, for B: the refusal after {A} holds for every
// set holding A, so A -> B -> T is proven with no question beyond its own.
TEST(BlockerSearch, ARefusalAfterAPrefixBoundsTheSetsHoldingIt) {
  ScriptedOracle o({"A", "B"}, {{"|T", No({{"A"}})}, {"|A", Yes()}, {"A|T", No({{"B"}})}, {"A|B", Yes()},
                                {"A B|T", Yes()}});
  const SearchResult r = BlockerSearch(&o, SearchOptions{});
  EXPECT_EQ(r.sequence, (Sequence{"A", "B", "T"}));
  EXPECT_TRUE(r.certificate.proven);
  EXPECT_EQ(r.certificate.method, "sound_bound");
  EXPECT_EQ(o.calls, 5);  // the script's every question, each once
}

// An answer that breaks soundness (T refused after A although its alternative is A) voids
// every blocker bound: the level is proven breadth-first over real prefixes, pruning nothing,
// on no assumption.
TEST(BlockerSearch, BrokenSoundnessIsProvenBreadthFirstWithoutPruning) {
  ScriptedOracle o({"A", "B"}, {{"|T", No({{"A"}})}, {"|A", Yes()}, {"A|T", No({{"A"}})}, {"|B", Yes()},
                                {"B|T", Yes()}});
  const SearchResult r = BlockerSearch(&o, SearchOptions{});
  EXPECT_EQ(r.sequence, (Sequence{"B", "T"}));
  EXPECT_TRUE(r.certificate.proven);
  EXPECT_EQ(r.certificate.method, "level_bfs");
  EXPECT_TRUE(r.certificate.assumptions.empty());
  ASSERT_FALSE(r.certificate.violations.empty());
  EXPECT_EQ(r.certificate.violations[0].rfind("T: sound blockers: refused after {A}", 0), 0u) << r.certificate.violations[0];
  EXPECT_EQ(o.calls, 5);
}

// An answer against a refusal names the assumption it breaks: relocated after a subset of
// where it was refused breaks monotonicity; after a superset without any alternative, soundness
// (then the breadth-first proof prunes nothing).
TEST(BlockerKnowledge, AContradictionNamesTheAssumptionItBreaks) {
  BlockerKnowledge k({"A", "B", "T"});
  ObjectSet none = k.EmptySet(), a = k.EmptySet();
  a.Insert(0);
  EXPECT_EQ(k.AddRefusal(a, 1, {}), "");
  EXPECT_EQ(k.AddFeasible(none, 1), "B: monotonicity: relocated after {} but refused after {A}");
  BlockerKnowledge sound({"A", "B", "T"});
  EXPECT_EQ(sound.AddRefusal(none, 1, {}), "");
  EXPECT_EQ(sound.AddFeasible(a, 1), "B: sound blockers: relocated after {A} without any alternative of its refusal after {}");
}

TEST(BlockerSearch, CountsTheOptimalSequencesWhenAsked) {
  // T waits for A or for B; both free: two optimal sequences, A -> T and B -> T
  const std::map<std::string, Answer> script = {
      {"|T", No({{"A"}, {"B"}})}, {"|A", Yes()}, {"|B", Yes()}, {"A|T", Yes()}, {"B|T", Yes()}};
  for (bool guaranteed : {false, true}) {
    ScriptedOracle o({"A", "B"}, script, guaranteed);
    SearchOptions options;
    options.count_optimal = true;
    const SearchResult r = BlockerSearch(&o, options);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.sequence.size(), 2u);
    EXPECT_TRUE(r.certificate.proven);
    EXPECT_EQ(r.optimal_count, 2) << "guaranteed " << guaranteed;
    EXPECT_EQ(o.calls, 5);
  }
  ScriptedOracle uncounted({"A", "B"}, script, true);
  EXPECT_EQ(BlockerSearch(&uncounted, SearchOptions{}).optimal_count, 0);
}

TEST(BlockerSearch, NoSolutionIsProvenWithoutAskingTheRest) {
  ScriptedOracle o({"A", "B"}, {{"|T", No({})}}, true);
  const SearchResult r = BlockerSearch(&o, SearchOptions{});
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.no_solution);
  EXPECT_TRUE(r.certificate.proven);
  EXPECT_EQ(o.calls, 1);
}

TEST(BlockerSearch, PrefersTheShorterAlternative) {
  // T waits for A and B together, or for C alone; C waits for D
  ScriptedOracle o({"A", "B", "C", "D"},
                   {{"|T", No({{"A", "B"}, {"C"}})}, {"|C", No({{"D"}})}, {"|A", Yes()}, {"|B", Yes()},
                    {"A|B", Yes()}, {"B|A", Yes()}, {"A B|T", Yes()}, {"B A|T", Yes()}, {"|D", Yes()}},
                   true);
  const SearchResult r = BlockerSearch(&o, SearchOptions{});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.sequence.size(), 3u);
  EXPECT_EQ(r.sequence.back(), "T");
  EXPECT_TRUE(r.certificate.proven);
  EXPECT_LE(o.calls, 6);
}

// A physics-like oracle: relocating C puts it where A stood in the way, so A, feasible from the
// start, is refused after C (monotonicity broken). The blocker reasoning would then believe A
// never relocatable again; the planner must notice and prove the optimum without assuming
// monotonicity.
TEST(BlockerSearch, AMonotonicityBreakFallsBackAndGivesNoFalseCertificate) {
  // the shortest by the answers: B -> A -> T (T needs A and B; A must come after B)
  std::map<std::string, Answer> script = {
      {"|T", No({{"A", "B"}, {"C"}})},
      {"|A", Yes()}, {"|B", Yes()}, {"|C", Yes()},
      {"C|T", No({{"A", "B"}})},
      {"C|A", No({})},  // C now stands in A's way
      {"C|B", Yes()},
      {"A|T", No({{"B"}})}, {"B|T", No({{"A"}})},
      {"A|B", No({})},  // A's slot takes B's way
      {"A|C", Yes()},
      {"B|A", Yes()}, {"B|C", Yes()},
      {"B A|T", Yes()}, {"C B|T", No({{"A"}})}, {"A C|T", No({{"B"}})}, {"B C|T", No({{"A"}})},
      {"C B|A", No({})}, {"A C|B", No({})}, {"B C|A", No({})}, {"B A|C", Yes()},
  };
  ScriptedOracle o({"A", "B", "C"}, script);
  const SearchResult r = BlockerSearch(&o, SearchOptions{});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.sequence, (Sequence{"B", "A", "T"}));
  EXPECT_FALSE(r.certificate.violations.empty());
  EXPECT_EQ(r.certificate.method, "sound_bound");
  for (const std::string& a : r.certificate.assumptions) EXPECT_NE(a, "monotone");
  // no shorter sequence is feasible by the script: T alone, or one object and T
  EXPECT_FALSE(script.at("|T").feasible);
  for (const char* x : {"A", "B", "C"}) {
    const std::string k = std::string(x) + "|T";
    EXPECT_TRUE(script.count(k) == 0 || !script.at(k).feasible) << k;
  }
}

TEST(BlockerSearch, TheSameAnswersGiveTheSameQuestions) {
  const SyntheticProblem p = GenerateSynthetic(25, 7, 3);
  auto run = [&] {
    SyntheticOracle o = OracleOf(p);
    return BlockerSearch(&o, SearchOptions{});
  };
  const SearchResult a = run(), b = run();
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.oracle_calls, b.oracle_calls);
  EXPECT_EQ(a.rounds, b.rounds);
}

// The measure on generated problems: the optimum proven in every seed with at most two
// calls per level of the optimum plus the objects its alternatives name.
TEST(BlockerSearch, ProvesGeneratedOptimaWithinTheCallBound) {
  for (const auto& [objects, level] : std::vector<std::pair<int, int>>{{15, 5}, {20, 7}, {30, 8}, {40, 10}}) {
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      const SyntheticProblem p = GenerateSynthetic(objects, level, seed);
      SyntheticOracle o = OracleOf(p);
      for (bool lookahead : {false, true}) {
        SearchOptions options;
        options.lookahead = lookahead;
        const SearchResult r = BlockerSearch(&o, options);
        const std::string what = std::to_string(objects) + "/" + std::to_string(level) + " seed " +
                                 std::to_string(seed) + (lookahead ? " lookahead" : "");
        EXPECT_EQ(r.sequence, p.optimum) << what;
        EXPECT_TRUE(r.certificate.proven) << what;
        EXPECT_LE(r.oracle_calls, 2 * level + r.named_objects) << what;
      }
    }
  }
}

TEST(BlockerSearch, StopsAtTheCallBudgetWithoutAProof) {
  SyntheticOracle oracle = Paper(15);
  SearchOptions options;
  options.max_calls = 5;
  const SearchResult r = BlockerSearch(&oracle, options);
  EXPECT_FALSE(r.certificate.proven);
  EXPECT_FALSE(r.found);
  EXPECT_LE(r.oracle_calls, 5);
  EXPECT_NE(r.certificate.stopped.find("call budget"), std::string::npos);
}

}  // namespace
}  // namespace qtree::taskplan

namespace qtree::taskplan {
namespace {

// A "no" whose cycle closes only after a relocation: T waits for B or C; C is free; after C,
// T waits for B and B waits for T. The start alone does not close T off, so the explanation
// lists the refusals with their prefixes and claims nothing to move by hand.
TEST(ExplainNoSolution, ACycleAfterAPrefixIsShownWithItsPrefix) {
  const std::vector<std::pair<Question, Answer>> answered = {
      {{{}, "T"}, No({{"B"}, {"C"}})}, {{{}, "C"}, Yes()}, {{{"C"}, "T"}, No({{"B"}})},
      {{{}, "B"}, No({{"C"}, {"T"}})}, {{{"C"}, "B"}, No({{"T"}})}};
  const NoSolutionExplanation e = ExplainNoSolution(answered, {"B", "C"}, "T");
  ASSERT_TRUE(e.found);
  const std::string text = e.ToText();
  EXPECT_NE(text.find("T (after C) waits for B\n"), std::string::npos) << text;
  EXPECT_NE(text.find("B (after C) waits for T\n"), std::string::npos) << text;
  EXPECT_TRUE(e.by_hand.empty());
  // closed at the start: T waits for B, B for T; moving B by hand breaks it
  const NoSolutionExplanation closed =
      ExplainNoSolution({{{{}, "T"}, No({{"B"}})}, {{{}, "B"}, No({{"T"}})}}, {"B"}, "T");
  ASSERT_TRUE(closed.found);
  EXPECT_EQ(closed.by_hand, std::vector<std::string>{"B"});
  EXPECT_EQ(closed.ToText(), "  T waits for B\n  B waits for T\n  move by hand to break it: B\n");
}

}  // namespace
}  // namespace qtree::taskplan
