// Tests for solvable_scene.
#include "generate/solvable_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/error.h"
#include "motion/relocation.h"
#include "oracle/physics_oracle.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "taskplan/blocker_search.h"
#include "taskplan/exact_solver.h"
#include "test_util.h"

namespace qtree::generate {
namespace {

// A request for N obstacles with the unique optimum at level L, from the layout seed given.
SolvableOptions Asked(int obstacles, int level, uint64_t seed) {
  SolvableOptions o;
  o.obstacles = obstacles;
  o.level = level;
  o.seed = seed;
  return o;
}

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
  EXPECT_THROW(scene::GenerateChainScene(11, 10, 1), InputError);  // deeper than the ring holds
  EXPECT_THROW(scene::GenerateChainScene(3, 6, 1), InputError);   // a chain of 5 needs 5
  EXPECT_THROW(scene::GenerateChainScene(61, 4, 1), InputError);  // the loader's limit
  SolvableOptions o;
  o.max_draws = 0;
  EXPECT_THROW(ValidateSolvableOptions(o), InputError);
}

// The generator's claim checked by an independent count: every feasible prefix visited
// (planning and STPIK check), the optimum's level and its uniqueness.
// Past what one row behind holds, three packed rows take the rest, up to the loader's 60: every
// layout loads back (the loader's rules), keeps the right side's slots within reach of the chain
// (from 1.3 rad round) and the chain's end clear of the rows; a ring too small for 60 says so.
TEST(ChainLayout, PackedRowsHoldUpToSixtyObstacles) {
  const std::string dir = qtree::testing::TempDir("chain_packed");
  int fitted = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    for (int n : {25, 40, 60}) {
      scene::SceneSpec s;
      try {
        s = scene::GenerateChainScene(n, 6, seed);
      } catch (const InputError& e) {
        EXPECT_EQ(n, 60) << e.what();
        EXPECT_NE(std::string(e.what()).find("do not fit a level-6 layout"), std::string::npos) << e.what();
        continue;
      }
      ++fitted;
      const scene::SceneSpec back =
          scene::LoadScene(qtree::testing::WriteFile(dir + "/c.yaml", scene::SceneToYaml(s, "t")));
      ASSERT_EQ(back.obstacles.size(), static_cast<size_t>(n));
      ASSERT_GE(back.zone.slots.size(), 6u);
      double first_right = 10.0;
      for (const auto& p : back.zone.slots) {
        const double b = std::atan2(p[1], p[0]);
        if (b < 0) first_right = std::min(first_right, -b);
      }
      EXPECT_LE(first_right, 1.3 + 1e-4) << n << " seed " << seed;  // as written: 6 digits
    }
  }
  EXPECT_GE(fitted, 8);  // 25 and 40 always
}

TEST(SolvableScene, AGeneratedSceneHasItsUniqueOptimumLevel) {
  SolvableOptions o = Asked(5, 3, 2);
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

// A 25-obstacle table (packed rows) gets its unique level-6 optimum by the second draw, and the
// blocker-guided search proves it again under sound blockers alone in a few calls per level.
TEST(SolvableScene, APackedTableOfTwentyFiveHasItsUniqueOptimum) {
  SolvableOptions o = Asked(25, 6, 1);
  const SolvableScene g = GenerateSolvableScene(o);
  ASSERT_TRUE(g.found);
  EXPECT_LE(g.draws.size(), 2u);  // the first draw: no sequence reaches its target
  ASSERT_EQ(g.optimum.size(), 6u);
  EXPECT_EQ(g.scene.obstacles.size(), 25u);
  motion::RelocationOptions planning;
  planning.physics = false;
  oracle::PhysicsOracle oracle(g.scene, planning, 2);
  const taskplan::SearchResult r = taskplan::BlockerSearch(&oracle, taskplan::SearchOptions{});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.sequence, g.optimum);
  EXPECT_TRUE(r.certificate.proven);
  EXPECT_EQ(r.certificate.method, "sound_bound");
  EXPECT_LE(r.oracle_calls, 30);
}

// With the household meshes: some cylinders of the layout are cans, scanned cans or bottles,
// loaded as a scene file would be, and the kept scene's optimum is still unique at its level
// (checked exhaustively on the kinematic layer); the YAML written loads back with its meshes.
TEST(SolvableScene, MeshesFromTheAssetsTakeCylindersPlaces) {
  SolvableOptions o = Asked(5, 3, 2);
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
