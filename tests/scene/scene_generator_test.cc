// Tests for scene_generator.
#include "scene/scene_generator.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::scene {
namespace {

TEST(SceneGenerator, WritesValidScenesThatLoadBack) {
  const std::string dir = qtree::testing::TempDir("gen");
  for (int n : {1, 5, 10, 15, 30, 60}) {
    const SceneSpec s = GenerateScene(n, 7);
    ASSERT_EQ(s.obstacles.size(), static_cast<size_t>(n));
    const std::string path = qtree::testing::WriteFile(dir + "/g.yaml", SceneToYaml(s, "test"));
    const SceneSpec back = LoadScene(path);
    ASSERT_EQ(back.obstacles.size(), s.obstacles.size());
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
      EXPECT_NEAR(back.obstacles[i].xy[0], s.obstacles[i].xy[0], 1e-5);
      EXPECT_EQ(back.obstacles[i].shape, s.obstacles[i].shape);
    }
  }
}

TEST(SceneGenerator, IsDeterministicPerSeed) {
  EXPECT_EQ(SceneToYaml(GenerateScene(8, 3), ""), SceneToYaml(GenerateScene(8, 3), ""));
  EXPECT_NE(SceneToYaml(GenerateScene(8, 3), ""), SceneToYaml(GenerateScene(8, 4), ""));
}

TEST(SceneGenerator, RefusesBadCounts) {
  EXPECT_THROW(GenerateScene(0, 1), InputError);
  EXPECT_THROW(GenerateScene(61, 1), InputError);
}

}  // namespace
}  // namespace qtree::scene
