// Tests for world.
#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "scene/scene_loader.h"
#include "sim/settle.h"
#include "test_util.h"

namespace qtree::sim {
namespace {

using qtree::testing::DataPath;

class BundledScene : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledScene, SettlesUprightAndStill) {
  const scene::SceneSpec s = scene::LoadScene(DataPath(std::string("scenes/") + GetParam() + ".yaml"));
  World world(s);
  const SettleReport report = Settle(world, s, 1.0);
  ASSERT_EQ(report.objects.size(), s.obstacles.size() + s.fixtures.size() + 1);  // fixtures too
  for (const RestingObject& o : report.objects) {
    EXPECT_LT(o.tilt * 180.0 / M_PI, 2.0) << o.name;
    EXPECT_LT(o.moved, 0.002) << o.name;
    // resting on the table and nothing else
    ASSERT_EQ(o.touching.size(), 1u) << o.name;
    EXPECT_EQ(o.touching[0], "world") << o.name;
  }
  EXPECT_TRUE(report.arm_contacts.empty());
}

INSTANTIATE_TEST_SUITE_P(Scenes, BundledScene,
                         ::testing::Values("scenario1", "scenario2", "scenario3", "mesh_test"));

TEST(World, SnapshotRestoreIsBitIdentical) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/scenario1.yaml"));
  World world(s);
  // disturb the arm so that the steps do real work
  world.mutable_data()->ctrl[1] += 0.3;
  world.Step(50);
  const Snapshot start = world.Save();
  world.Step(1000);
  const Snapshot a = world.Save();
  world.Restore(start);
  world.Step(1000);
  const Snapshot b = world.Save();
  ASSERT_EQ(a.qpos.size(), b.qpos.size());
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(0, std::memcmp(a.qpos.data(), b.qpos.data(), sizeof(mjtNum) * a.qpos.size()));
  EXPECT_EQ(0, std::memcmp(a.qvel.data(), b.qvel.data(), sizeof(mjtNum) * a.qvel.size()));
  EXPECT_EQ(0, std::memcmp(a.qacc_warmstart.data(), b.qacc_warmstart.data(),
                           sizeof(mjtNum) * a.qacc_warmstart.size()));
  // and the arm did move between the two snapshots
  EXPECT_GT(std::abs(a.qpos[1] - start.qpos[1]), 0.05);
}

TEST(World, ReportsContactsByBodyName) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/scenario1.yaml"));
  World world(s);
  world.Step(100);
  int on_table = 0;
  for (const Contact& c : world.Contacts()) {
    if ((c.body1 == "world" && c.body2 == "O1") || (c.body1 == "O1" && c.body2 == "world")) {
      ++on_table;
      EXPECT_TRUE(c.geom1 == "table_top" || c.geom2 == "table_top");
    }
  }
  EXPECT_GT(on_table, 0);
  // O1 weighs 0.2 kg: the table carries its weight
  double force = 0.0;
  for (const Contact& c : world.Contacts()) {
    if (c.body1 == "O1" || c.body2 == "O1") force += c.normal_force;
  }
  EXPECT_NEAR(force, 0.2 * 9.81, 0.1);
}

TEST(World, RefusesAModelMujocoCannotCompile) {
  scene::ComposedModel bad{"<mujoco><worldbody><geom type='sphere'/></worldbody></mujoco>", {}, {}};
  EXPECT_THROW(World w(bad), SimError);
}

TEST(World, TurnsInstabilityIntoAnError) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/scenario1.yaml"));
  World world(s);
  // a huge velocity blows the simulation up; MuJoCo's warning must surface as SimError
  world.mutable_data()->qvel[0] = 1e30;
  EXPECT_THROW(world.Step(10), SimError);
}

}  // namespace
}  // namespace qtree::sim
