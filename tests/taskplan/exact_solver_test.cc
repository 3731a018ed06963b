// Tests for exact_solver.
#include "taskplan/exact_solver.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace qtree::taskplan
