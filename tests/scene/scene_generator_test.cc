// Tests for scene_generator.
#include "scene/scene_generator.h"

#include <gtest/gtest.h>

#include <cmath>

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

// Generated for the Panda: its name written, every object inside its side-grasp band (0.55 ..
// 0.85 m, narrower than the Jaco2's), and it loads back naming the arm; a name no bundled arm
// has is refused.
TEST(SceneGenerator, AnArmNamedHoldsTheObjectsToItsBand) {
  const std::string dir = qtree::testing::TempDir("gen_arm");
  for (const SceneSpec& s : {GenerateScene(12, 3, "panda"), GenerateChainScene(15, 6, 2, "panda")}) {
    ASSERT_NE(s.arm, nullptr);
    EXPECT_EQ(s.arm_name, "panda");
    for (const ObjectSpec& o : s.obstacles) {
      const double r = std::hypot(o.xy[0], o.xy[1]);
      EXPECT_GE(r, 0.55) << o.name;
      EXPECT_LE(r, 0.85) << o.name;
    }
    const SceneSpec back = LoadScene(qtree::testing::WriteFile(dir + "/" + s.name + ".yaml", SceneToYaml(s, "test")));
    ASSERT_NE(back.arm, nullptr);
    EXPECT_EQ(back.Arm().name, "panda");
  }
  EXPECT_THROW(GenerateScene(4, 1, "ur5"), InputError);
}

// Every key the loader reads comes back: a fixture, the arm base turned, a mesh written y up
// with a box bound, the keep_ways placement, a camera, physics and render options.
TEST(SceneGenerator, AWrittenSceneLoadsBackWithEveryKey) {
  const std::string dir = qtree::testing::TempDir("gen_keys");
  qtree::testing::WriteFile(dir + "/brick.obj",
                            "v 0 0 0\nv 0.06 0 0\nv 0.06 0.1 0\nv 0 0.1 0\nv 0 0 0.04\nv 0.06 0 0.04\nv 0.06 0.1 0.04\n"
                            "v 0 0.1 0.04\nf 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                            "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  const std::string text = R"(name: keys
table: {size: [1.2, 1.6], center: [0.45, 0.0], height: 0.72}
robot: {base: [0.0, 0.0], yaw: 0.3}
target: {name: target, shape: cylinder, radius: 0.03, height: 0.14, position: [0.7, 0.0], place: [0.5, -0.4]}
obstacles:
  - {name: brick, shape: mesh, mesh: brick.obj, up: y, bound: box, position: [0.6, 0.2], yaw: 0.4, mass: 0.3}
  - {name: can, shape: cylinder, radius: 0.03, height: 0.12, position: [0.6, -0.2]}
fixtures:
  - {name: wall, shape: box, size: [0.04, 0.3, 0.2], position: [0.9, 0.0]}
relocation_zone:
  placement: keep_ways
  slots: [[0.3, 0.55], [0.2, -0.6]]
cameras:
  - {name: side, position: [0.5, -1.2, 1.3], lookat: [0.6, 0.0, 0.75], fovy: 50}
physics: {timestep: 0.001, noslip_iterations: 5, grasp: weld}
render: {width: 800, height: 600}
)";
  const SceneSpec s = LoadSceneText(text, dir + "/keys.yaml", dir);
  const std::string yaml = SceneToYaml(s, "again");
  const SceneSpec back = LoadSceneText(yaml, dir + "/back.yaml", dir);
  EXPECT_EQ(SceneToYaml(back, "again"), yaml);
  EXPECT_DOUBLE_EQ(back.robot_yaw, 0.3);
  ASSERT_EQ(back.fixtures.size(), 1u);
  EXPECT_EQ(back.fixtures[0].name, "wall");
  EXPECT_TRUE(back.fixtures[0].is_fixture);
  const ObjectSpec& brick = back.obstacles[0];
  EXPECT_EQ(brick.mesh_up, 'y');
  EXPECT_TRUE(brick.mesh_bound_is_box);
  EXPECT_NEAR(brick.height, 0.1, 1e-6);  // the file's y, now up
  EXPECT_EQ(brick.mesh_stl, s.obstacles[0].mesh_stl);
  EXPECT_TRUE(back.zone.keep_ways);
  ASSERT_EQ(back.cameras.size(), 1u);
  EXPECT_EQ(back.cameras[0].name, "side");
  EXPECT_DOUBLE_EQ(back.cameras[0].fovy, 50.0);
  EXPECT_DOUBLE_EQ(back.physics.timestep, 0.001);
  EXPECT_EQ(back.physics.noslip_iterations, 5);
  EXPECT_TRUE(back.physics.weld_grasp);
  EXPECT_EQ(back.render_width, 800);
  EXPECT_EQ(back.render_height, 600);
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
