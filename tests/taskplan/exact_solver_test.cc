// Tests for exact_solver.
#include "taskplan/exact_solver.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "taskplan/synthetic_oracle.h"
#include "test_util.h"

namespace qtree::taskplan {
namespace {

TEST(ExactSolver, TotalSequencesFollowsEquationSeven) {
  EXPECT_DOUBLE_EQ(TotalSequences(1), 1);
  EXPECT_DOUBLE_EQ(TotalSequences(3), 3 + 6 + 6);
  EXPECT_DOUBLE_EQ(TotalSequences(5), 325);
}

// The paper-shaped synthetic scenarios have the structure their files claim.
struct Shape {
  const char* file;
  int level;
  int feasible;
  int obstacles;
};

class PaperScenario : public ::testing::TestWithParam<Shape> {};

TEST_P(PaperScenario, HasAUniqueOptimumAndFewFeasibleSequences) {
  const Shape s = GetParam();
  SyntheticOracle o = SyntheticOracle::FromFile(qtree::testing::DataPath(s.file));
  const ScenarioAnalysis a = AnalyzeExhaustive(&o);
  EXPECT_TRUE(a.solvable);
  EXPECT_FALSE(a.truncated);
  EXPECT_EQ(static_cast<int>(o.Obstacles().size()), s.obstacles);
  EXPECT_EQ(a.optimal_level, s.level);
  EXPECT_EQ(a.optimal_count, 1);
  EXPECT_EQ(a.feasible_count, s.feasible);
  EXPECT_EQ(a.optimal.back(), "T");
}

INSTANTIATE_TEST_SUITE_P(
    Synthetic, PaperScenario,
    ::testing::Values(Shape{"scenes/synthetic/paper_n5.yaml", 4, 10, 5},
                      Shape{"scenes/synthetic/paper_n10.yaml", 5, 20, 10},
                      Shape{"scenes/synthetic/paper_n15.yaml", 6, 20, 15}),
    // a stable name (the default prints the struct's bytes, pointers included)
    [](const ::testing::TestParamInfo<Shape>& info) { return "N" + std::to_string(info.param.obstacles); });


// An oracle that answers as a synthetic one and notes how wide each batch that reached it was.
class WidthsOracle : public FeasibilityOracle {
 public:
  explicit WidthsOracle(SyntheticOracle inner) : inner_(std::move(inner)) {}
  std::vector<std::string> Obstacles() const override { return inner_.Obstacles(); }
  std::string Target() const override { return inner_.Target(); }
  std::string ContentHash() const override { return inner_.ContentHash(); }
  std::vector<size_t> widths;

 protected:
  Answer DoAsk(const Sequence& relocated, const std::string& object) override {
    return inner_.Ask(relocated, object);
  }
  std::vector<Answer> DoAskMany(const std::vector<Question>& questions) override {
    widths.push_back(questions.size());
    return FeasibilityOracle::DoAskMany(questions);
  }

 private:
  SyntheticOracle inner_;
};

// Two analyses of the same problem found the same (`b` through `batched`, which was asked each
// question once).
void ExpectTheSameAnalysis(const ScenarioAnalysis& a, const ScenarioAnalysis& b, const WidthsOracle& batched,
                           const char* file) {
  EXPECT_EQ(a.optimal, b.optimal) << file;
  EXPECT_EQ(a.optimal_level, b.optimal_level) << file;
  EXPECT_EQ(a.optimal_count, b.optimal_count) << file;
  EXPECT_EQ(a.feasible_count, b.feasible_count) << file;
  EXPECT_EQ(a.oracle_calls, b.oracle_calls) << file;
  EXPECT_EQ(a.monotonicity_violations, b.monotonicity_violations) << file;
  EXPECT_EQ(a.violation_examples, b.violation_examples) << file;
  size_t asked = 0;
  for (size_t w : batched.widths) asked += w;
  EXPECT_EQ(asked, static_cast<size_t>(b.oracle_calls)) << file;
}

// By levels the analysis asks the same questions in a batch per level, as wide as the level's
// prefixes times the objects left, and finds the same optimum, counts, calls and violations.
TEST(ExactSolver, LevelBatchesAskTheSameQuestionsInWideBatches) {
  for (const char* file : {"scenes/synthetic/paper_n5.yaml", "scenes/synthetic/paper_n10.yaml"}) {
    WidthsOracle by_prefix(SyntheticOracle::FromFile(qtree::testing::DataPath(file)));
    WidthsOracle by_level(SyntheticOracle::FromFile(qtree::testing::DataPath(file)));
    const ScenarioAnalysis a = AnalyzeExhaustive(&by_prefix);
    int reports = 0;
    const ScenarioAnalysis b =
        AnalyzeExhaustive(&by_level, 10000000, [&](const AnalysisProgress&) { ++reports; }, AnalysisBatches::kLevel);
    ExpectTheSameAnalysis(a, b, by_level, file);
    EXPECT_EQ(by_prefix.Answered().size(), by_level.Answered().size()) << file;
    // a batch per level (the optimum's level, and the longer prefixes that lead on), against
    // one per feasible prefix
    EXPECT_LT(by_level.widths.size(), by_prefix.widths.size()) << file;
    EXPECT_LE(by_level.widths.size(), by_level.Obstacles().size() + 1) << file;
    EXPECT_GT(*std::max_element(by_level.widths.begin(), by_level.widths.end()),
              *std::max_element(by_prefix.widths.begin(), by_prefix.widths.end())) << file;
    EXPECT_GE(reports, static_cast<int>(by_level.widths.size())) << file;
  }
}

// By children the analysis asks, on entering a prefix, every question of its feasible children
// in one batch: the same questions once each, the same results, fewer and wider batches.
TEST(ExactSolver, ChildrenBatchesAskTheSameQuestionsInFewerBatches) {
  for (const char* file : {"scenes/synthetic/paper_n5.yaml", "scenes/synthetic/paper_n10.yaml"}) {
    WidthsOracle by_prefix(SyntheticOracle::FromFile(qtree::testing::DataPath(file)));
    WidthsOracle by_children(SyntheticOracle::FromFile(qtree::testing::DataPath(file)));
    const ScenarioAnalysis a = AnalyzeExhaustive(&by_prefix);
    const ScenarioAnalysis b = AnalyzeExhaustive(&by_children, 10000000, {}, AnalysisBatches::kChildren);
    ExpectTheSameAnalysis(a, b, by_children, file);
    EXPECT_LT(by_children.widths.size(), by_prefix.widths.size()) << file;
    EXPECT_GT(*std::max_element(by_children.widths.begin(), by_children.widths.end()),
              *std::max_element(by_prefix.widths.begin(), by_prefix.widths.end())) << file;
  }
}

}  // namespace
}  // namespace qtree::taskplan
