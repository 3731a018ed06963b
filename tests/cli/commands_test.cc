// Tests for commands.
#include "cli/commands.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_util.h"

namespace qtree::cli {
namespace {

using qtree::testing::DataPath;
using qtree::testing::RunQtree;
using qtree::testing::TempDir;

TEST(Cli, SceneCheckSummarisesAndExitsZero) {
  const auto r = RunQtree("scene check " + DataPath("scenes/scenario1.yaml"), "check");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("target"), std::string::npos);
  EXPECT_NE(r.out.find("O5"), std::string::npos);
}

TEST(Cli, SceneCheckJsonListsObjects) {
  const auto r = RunQtree("scene check --json " + DataPath("scenes/scenario1.yaml"), "json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"objects\""), std::string::npos);
}

TEST(Cli, BadSceneExitsTwoNamingFileAndLine) {
  const std::string dir = TempDir("cli_bad");
  const std::string path = qtree::testing::WriteFile(dir + "/s.yaml", "name: x\ntable: 3\n");
  const auto r = RunQtree("scene mjcf " + path + " -o " + dir + "/out.xml", "bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":2:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.xml"));  // nothing written
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(RunQtree("scene frobnicate", "usage").exit_code, 2);
  EXPECT_EQ(RunQtree("", "empty").exit_code, 2);
}

TEST(Cli, SceneMjcfWritesModelAndMeshes) {
  const std::string dir = TempDir("cli_mjcf");
  const auto r = RunQtree("scene mjcf " + DataPath("scenes/mesh_test.yaml") + " -o " + dir +
                              "/m.xml", "mjcf");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/m.xml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/bottle.stl"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/mug.stl"));
  // stock MuJoCo compiles it
  EXPECT_EQ(0, std::system(("mujoco-compile " + dir + "/m.xml " + dir + "/m.mjb >/dev/null").c_str()));
}

TEST(Cli, SceneGenerateIsReproducible) {
  const auto a = RunQtree("scene generate --obstacles 6 --seed 11", "gen_a");
  const auto b = RunQtree("scene generate --obstacles 6 --seed 11", "gen_b");
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("O6"), std::string::npos);
}

}  // namespace
}  // namespace qtree::cli
