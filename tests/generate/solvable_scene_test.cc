// Tests for solvable_scene.
#include "generate/solvable_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "common/error.h"
#include "motion/relocation.h"
#include "oracle/physics_oracle.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "taskplan/exact_solver.h"
#include "test_util.h"

namespace qtree::generate {
namespace {

TEST(ChainLayout, LoadsBackWithShuffledNamesAndIsDeterministic) {
  const std::string dir = qtree::testing::TempDir("chain");
  const scene::SceneSpec s = scene::GenerateChainScene(12, 5, 3);
  ASSERT_EQ(s.obstacles.size(), 12u);
  const scene::SceneSpec back = scene::LoadScene(qtree::testing::WriteFile(dir + "/c.yaml", scene::SceneToYaml(s, "t")));
  ASSERT_EQ(back.obstacles.size(), 12u);
  std::set<std::string> names;
  for (const scene::ObjectSpec& o : back.obstacles) names.insert(o.name);
  EXPECT_EQ(names.size(), 12u);
  EXPECT_GE(back.zone.slots.size(), 5u);
  EXPECT_EQ(scene::SceneToYaml(s, ""), scene::SceneToYaml(scene::GenerateChainScene(12, 5, 3), ""));
  EXPECT_NE(scene::SceneToYaml(s, ""), scene::SceneToYaml(scene::GenerateChainScene(12, 5, 4), ""));
  // the chain's first object (next to the target) is not always O1
  std::set<std::array<double, 2>> first;
  for (uint64_t seed = 1; seed <= 6; ++seed) first.insert(scene::GenerateChainScene(8, 4, seed).Find("O1")->xy);
  EXPECT_GT(first.size(), 1u);
}

TEST(ChainLayout, RefusesLevelsAndCountsItCannotLayOut) {
  EXPECT_THROW(scene::GenerateChainScene(5, 0, 1), InputError);
  EXPECT_THROW(scene::GenerateChainScene(9, 8, 1), InputError);   // deeper than the ring holds
  EXPECT_THROW(scene::GenerateChainScene(3, 6, 1), InputError);   // a chain of 5 needs 5
  EXPECT_THROW(scene::GenerateChainScene(17, 4, 1), InputError);
  SolvableOptions o;
  o.max_draws = 0;
  EXPECT_THROW(o.Validate(), InputError);
}

// The generator's claim checked by an independent count: every feasible prefix visited
// (planning and STPIK check), the optimum's level and its uniqueness.
TEST(SolvableScene, AGeneratedSceneHasItsUniqueOptimumLevel) {
  SolvableOptions o;
  o.obstacles = 5;
  o.level = 3;
  o.seed = 2;
  const SolvableScene g = GenerateSolvableScene(o);
  ASSERT_TRUE(g.found);
  ASSERT_EQ(g.optimum.size(), 3u);
  EXPECT_EQ(g.optimum.back(), "target");
  ASSERT_FALSE(g.draws.empty());
  EXPECT_TRUE(g.draws.back().kept);
  EXPECT_EQ(g.scene.obstacles.size(), 5u);
  motion::RelocationOptions planning;
  planning.physics = false;
  oracle::PhysicsOracle oracle(g.scene, planning, 2);
  const taskplan::ScenarioAnalysis a = taskplan::AnalyzeExhaustive(&oracle);
  ASSERT_TRUE(a.solvable);
  EXPECT_FALSE(a.truncated);
  EXPECT_EQ(a.optimal_level, 3);
  EXPECT_EQ(a.optimal_count, 1);
  EXPECT_EQ(a.optimal, g.optimum);
}

// With the household meshes: some cylinders of the layout are cans, scanned cans or bottles,
// loaded as a scene file would be, and the kept scene's optimum is still unique at its level
// (checked exhaustively on the kinematic layer); the YAML written loads back with its meshes.
TEST(SolvableScene, MeshesFromTheAssetsTakeCylindersPlaces) {
  SolvableOptions o;
  o.obstacles = 5;
  o.level = 3;
  o.seed = 2;
  o.meshes = qtree::testing::DataPath("assets");
  const SolvableScene g = GenerateSolvableScene(o);
  ASSERT_TRUE(g.found);
  int meshes = 0;
  for (const scene::ObjectSpec& x : g.scene.obstacles) {
    if (x.shape != scene::Shape::kMesh) continue;
    ++meshes;
    EXPECT_FALSE(x.mesh_stl.empty()) << x.name;
    EXPECT_NEAR(x.radius, 0.0325, 0.002) << x.name;  // a can (3.3 cm) or a bottle (3.2 cm)
  }
  EXPECT_GE(meshes, 1);
  motion::RelocationOptions planning;
  planning.physics = false;
  oracle::PhysicsOracle oracle(g.scene, planning, 2);
  const taskplan::ScenarioAnalysis a = taskplan::AnalyzeExhaustive(&oracle);
  ASSERT_TRUE(a.solvable);
  EXPECT_EQ(a.optimal_level, 3);
  EXPECT_EQ(a.optimal_count, 1);
  EXPECT_EQ(a.optimal, g.optimum);
  const scene::SceneSpec back = scene::LoadSceneText(scene::SceneToYaml(g.scene, "again"), "again.yaml", ".");
  EXPECT_EQ(std::count_if(back.obstacles.begin(), back.obstacles.end(),
                          [](const scene::ObjectSpec& x) { return x.shape == scene::Shape::kMesh; }),
            meshes);
}

}  // namespace
}  // namespace qtree::generate
