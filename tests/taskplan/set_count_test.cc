// Tests for set_count.
#include "taskplan/set_count.h"

#include <gtest/gtest.h>

#include "taskplan/exact_solver.h"
#include "taskplan/synthetic_generator.h"
#include "taskplan/synthetic_oracle.h"
#include "test_util.h"

namespace qtree::taskplan {
namespace {

TEST(SetCount, AgreesWithTheExhaustiveSearch) {
  std::vector<SyntheticOracle> oracles;
  for (int n : {5, 10, 15}) {
    oracles.push_back(SyntheticOracle::FromFile(
        qtree::testing::DataPath("scenes/synthetic/paper_n" + std::to_string(n) + ".yaml")));
  }
  for (uint64_t seed = 1; seed <= 3; ++seed) oracles.push_back(OracleOf(GenerateSynthetic(9, 4, seed)));
  for (SyntheticOracle& o : oracles) {
    const SetCount c = CountBySets(o);
    ASSERT_TRUE(c.complete) << c.why_not;
    const ScenarioAnalysis x = AnalyzeExhaustive(&o);
    ASSERT_FALSE(x.truncated);
    EXPECT_EQ(static_cast<int64_t>(c.feasible), x.feasible_count);
    EXPECT_EQ(static_cast<int64_t>(c.optimal), x.optimal_count);
    EXPECT_EQ(c.optimal_level, x.optimal_level);
    EXPECT_EQ(static_cast<int64_t>(c.questions), x.oracle_calls);
  }
}

TEST(SetCount, HandCountedProblem) {
  // A and B free, T needs both: the orders A B T and B A T, and nothing shorter
  SyntheticOracle o("T", {"A", "B", "C"}, {{"A", {{}}}, {"B", {{}}}, {"T", {{"A", "B"}}}});
  const SetCount c = CountBySets(o);
  ASSERT_TRUE(c.complete);
  EXPECT_EQ(c.optimal_level, 3);
  EXPECT_EQ(static_cast<int>(c.optimal), 2);
  EXPECT_EQ(static_cast<int>(c.feasible), 2);  // C is never relocatable: no longer sequences
  EXPECT_EQ(o.computed_calls(), 0);           // counting is not asking
}

TEST(SetCount, SaysWhenACountIsOutOfReach) {
  // 30 free objects and a target that needs them all: C(30, 15) sets in the middle layer
  std::vector<std::string> objects;
  std::map<std::string, std::vector<std::set<std::string>>> access;
  std::set<std::string> all;
  for (int i = 1; i <= 30; ++i) {
    objects.push_back("O" + std::to_string(i));
    access[objects.back()] = {{}};
    all.insert(objects.back());
  }
  access["T"] = {all};
  SyntheticOracle o("T", objects, access);
  const SetCount c = CountBySets(o, 100000);
  EXPECT_FALSE(c.complete);
  EXPECT_NE(c.why_not.find("100000"), std::string::npos) << c.why_not;
}

TEST(SetCount, CountsTenToTheThirteenSequencesOnTwentyObjects) {
  // 20 free objects, the target needs O1: every arrangement of a subset without O1... with O1
  std::vector<std::string> objects;
  std::map<std::string, std::vector<std::set<std::string>>> access;
  for (int i = 1; i <= 20; ++i) {
    objects.push_back("O" + std::to_string(i));
    access[objects.back()] = {{}};
  }
  access["T"] = {{"O1"}};
  SyntheticOracle o("T", objects, access);
  const SetCount c = CountBySets(o);
  ASSERT_TRUE(c.complete);
  // sequences of k distinct objects containing O1: k * 19! / (20 - k)!
  long double expected = 0, falling = 1;  // 19 * 18 * ... (k - 1 factors)
  for (int k = 1; k <= 20; ++k) {
    if (k > 1) falling *= 20 - k + 1;
    expected += k * falling;
  }
  EXPECT_GT(expected, 1e13L);
  EXPECT_NEAR(static_cast<double>(c.feasible / expected), 1.0, 1e-12);
  EXPECT_EQ(c.optimal_level, 2);
}

}  // namespace
}  // namespace qtree::taskplan
