// Tests for physics_oracle.
#include "cli/physics_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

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

namespace qtree::cli {
namespace {

// What the blocker-guided search assumes of the motion layer, tested where the bundled scenes
// reach (planning and STPIK check): monotonicity, one object at a time. At every feasible
// prefix P, is an object feasible after P still feasible after P and any other object feasible
// there? Scenario 2 is the one with a free object beside its chain (O10), and it is not: once
// O5 is set down in its slot, the carry of O10 to the next free slot runs into it.
TEST(PhysicsOracle, Scenario2BreaksMonotonicityWhereASetDownBlocksACarry) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/scenario2.yaml"));
  PhysicsOracle oracle(s, RelocationOptionsOf(true), 2);
  std::vector<std::string> objects = oracle.Obstacles();
  objects.push_back(oracle.Target());
  std::vector<std::string> broken;
  int checked = 0;
  std::function<void(const taskplan::Sequence&)> visit = [&](const taskplan::Sequence& prefix) {
    std::vector<taskplan::Question> batch;
    for (const std::string& x : objects) {
      if (std::find(prefix.begin(), prefix.end(), x) == prefix.end()) batch.push_back({prefix, x});
    }
    const std::vector<taskplan::Answer> here = oracle.AskMany(batch);
    for (size_t y = 0; y < batch.size(); ++y) {
      if (!here[y].feasible || batch[y].object == oracle.Target()) continue;
      taskplan::Sequence next = prefix;
      next.push_back(batch[y].object);
      for (size_t x = 0; x < batch.size(); ++x) {
        if (x == y || !here[x].feasible) continue;
        ++checked;
        if (!oracle.Ask(next, batch[x].object).feasible) {
          std::string p;
          for (const std::string& n : next) p += n + " ";
          broken.push_back(batch[x].object + " after " + p);
        }
      }
      visit(next);
    }
  };
  visit({});
  EXPECT_GT(checked, 5);
  EXPECT_EQ(broken, (std::vector<std::string>{"O10 after O6 O3 O5 "}));
}

}  // namespace
}  // namespace qtree::cli
