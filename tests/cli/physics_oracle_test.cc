// Tests for physics_oracle.
#include "cli/physics_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "cli/plan_commands.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::cli {
namespace {

using qtree::testing::DataPath;

// A batch answered on two worlds gives the same answers, records and counts as on one, even
// when a question needs a prefix that another question of the batch is computing.
TEST(PhysicsOracle, ABatchOnTwoWorldsAnswersAsOnOne) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  const std::vector<taskplan::Question> batch = {
      {{}, "B"}, {{}, "target"}, {{"B"}, "target"}, {{}, "B"}};
  std::vector<std::vector<taskplan::Answer>> answers;
  std::vector<std::vector<std::string>> outcomes;
  for (int threads : {1, 2}) {
    PhysicsOracle oracle(s, RelocationOptionsOf(false), threads);
    answers.push_back(oracle.AskMany(batch));
    EXPECT_EQ(oracle.computed_calls(), 3) << threads;  // the repeated question is asked once
    std::vector<std::string> o;
    for (const auto& c : oracle.calls()) o.push_back(c.outcome);
    outcomes.push_back(o);
    // the states reached agree: the world after B shows B at its slot in both
    std::string why;
    ASSERT_TRUE(oracle.ShowStateAfter({"B"}, &why)) << why;
  }
  ASSERT_EQ(answers[0].size(), 4u);
  EXPECT_EQ(answers[0], answers[1]);
  EXPECT_EQ(outcomes[0], outcomes[1]);
  EXPECT_TRUE(answers[0][0].feasible);   // B is free
  EXPECT_FALSE(answers[0][1].feasible);  // the target waits for B
  const auto& blockers = answers[0][1].blockers;
  EXPECT_NE(std::find(blockers.begin(), blockers.end(), std::vector<std::string>{"B"}), blockers.end());
  EXPECT_TRUE(answers[0][2].feasible);   // and is free after it
  EXPECT_EQ(answers[0][3], answers[0][0]);
}

}  // namespace
}  // namespace qtree::cli
