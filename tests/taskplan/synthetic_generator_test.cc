// Tests for synthetic_generator.
#include "taskplan/synthetic_generator.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "taskplan/set_count.h"
#include "taskplan/synthetic_oracle.h"
#include "test_util.h"

namespace qtree::taskplan {
namespace {

TEST(SyntheticGenerator, UniqueOptimumAtTheAskedLevel) {
  for (const auto& [objects, level] : std::vector<std::pair<int, int>>{{8, 3}, {12, 5}, {18, 6}}) {
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      const SyntheticProblem p = GenerateSynthetic(objects, level, seed);
      ASSERT_EQ(static_cast<int>(p.optimum.size()), level);
      // read back through the file format, then counted independently by sets
      const std::string path = qtree::testing::TempDir("gen") + "/p.yaml";
      qtree::testing::WriteFile(path, SyntheticToYaml(p, "test"));
      const SyntheticOracle o = SyntheticOracle::FromFile(path);
      const SetCount c = CountBySets(o);
      ASSERT_TRUE(c.complete);
      EXPECT_EQ(c.optimal_level, level) << objects << " seed " << seed;
      EXPECT_EQ(static_cast<int>(c.optimal), 1) << objects << " seed " << seed;
      EXPECT_GT(c.feasible, 1.0L);  // other routes exist
    }
  }
}

TEST(SyntheticGenerator, SameSeedSameProblem) {
  const std::string a = SyntheticToYaml(GenerateSynthetic(30, 8, 7), "x");
  const std::string b = SyntheticToYaml(GenerateSynthetic(30, 8, 7), "x");
  const std::string c = SyntheticToYaml(GenerateSynthetic(30, 8, 8), "x");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SyntheticGenerator, RefusesImpossibleRequests) {
  EXPECT_THROW(GenerateSynthetic(0, 2, 1), InputError);
  EXPECT_THROW(GenerateSynthetic(5, 7, 1), InputError);
  EXPECT_THROW(GenerateSynthetic(5, 1, 1), InputError);
}

}  // namespace
}  // namespace qtree::taskplan
