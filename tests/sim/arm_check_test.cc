// Tests for an arm's description and its check against the MJCF.
#include "sim/arm_check.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/error.h"
#include "scene/arm_description.h"
#include "scene/mjcf_composer.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"
#include "test_util.h"

namespace qtree::sim {
namespace {

using qtree::testing::DataPath;
using qtree::testing::ReadText;
using qtree::testing::TempDir;
using qtree::testing::WriteFile;

// The bundled description with `from` replaced by `to`, the MJCF named by its absolute path.
std::string Edited(const std::string& dir, const std::string& tag, const std::string& from, const std::string& to) {
  std::string text = ReadText(DataPath("mjcf/j2s7s300.yaml"));
  const std::string mjcf = "mjcf: j2s7s300.xml";
  text.replace(text.find(mjcf), mjcf.size(), "mjcf: " + DataPath("mjcf/j2s7s300.xml"));
  if (!from.empty()) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return WriteFile(dir + "/" + tag + ".yaml", text);
}

// The problem of reading and checking a description that says `says`: its line and message
// ({0, ""}: none does; {0, "accepted"}: the description passed).
std::pair<int, std::string> ProblemSaying(const std::string& path, const std::string& says) {
  try {
    CheckArmModel(scene::LoadArmDescription(path));
  } catch (const InputError& e) {
    for (const InputProblem& p : e.problems()) {
      EXPECT_EQ(p.file, path);
      if (p.message.find(says) != std::string::npos) return {p.line, p.message};
    }
    ADD_FAILURE() << path << ": no problem says '" << says << "': " << e.what();
    return {0, ""};
  }
  return {0, "accepted"};
}

// The line of the first line of `path` holding `text` (1-based).
int LineHolding(const std::string& path, const std::string& text) {
  const std::string all = ReadText(path);
  const size_t at = all.find(text);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(all.begin(), all.begin() + static_cast<long>(at), '\n'));
}

TEST(ArmDescription, TheBundledJaco2IsWhatTheKinematicsUse) {
  const scene::ArmDescription& arm = scene::BundledArm();
  const ArmCheckReport r = CheckArmModel(arm);
  ASSERT_EQ(r.joints.size(), static_cast<size_t>(kArmDof));
  World world(scene::LoadScene(DataPath("scenes/free_test.yaml")));
  ArmKinematics kin(world);
  for (int k = 0; k < kArmDof; ++k) {
    EXPECT_EQ(r.joints[k].type, "hinge");
    EXPECT_DOUBLE_EQ(r.joints[k].lo, kin.limits().lo[k]) << k;
    EXPECT_DOUBLE_EQ(r.joints[k].hi, kin.limits().hi[k]) << k;
    EXPECT_NEAR(r.joints[k].max_speed, kin.limits().max_speed[k], 1e-12) << k;  // 36 or 48 deg/s
    EXPECT_GE(r.joints[k].capsules, 1);
  }
  EXPECT_NEAR(r.joints[0].max_speed * 180.0 / M_PI, 36.0, 1e-9);
  EXPECT_NEAR(r.joints[6].max_speed * 180.0 / M_PI, 48.0, 1e-9);
  EXPECT_GT(r.tool_reach_at_home, 0.3);
  EXPECT_TRUE(arm.IsArmBody("j2s7s300_link_3"));
  EXPECT_TRUE(arm.IsArmBody("finger_tip_2"));
  EXPECT_FALSE(arm.IsArmBody("O1"));
}

TEST(ArmDescription, EachKindOfMistakeIsRefusedAtItsLine) {
  const std::string dir = TempDir("arm_mistakes");
  struct Mistake {
    std::string tag, from, to, key, says;
  };
  const std::vector<Mistake> mistakes = {
      {"unknown_key", "home_key: home", "home_key: home\nhome_ky: x", "home_ky", "home_ky"},
      {"no_joint", "joint_4, joint_5", "joint_4, joint_9", "joints:", "no joint 'joint_9'"},
      {"order", "joint_2, joint_3", "joint_3, joint_2", "joints:", "not the chain's order"},
      {"link", "j2s7s300_link_1, j2s7s300_link_2", "j2s7s300_link_2, j2s7s300_link_1", "links:", "turns body"},
      {"actuator", "act_joint_1, act_joint_2", "act_joint_2, act_joint_1", "actuators:", "does not drive"},
      {"tool", "tool_site: tcp", "tool_site: tip", "tool_site:", "no site 'tip'"},
      {"hand", "hand: j2s7s300_link_7", "hand: j2s7s300_link_3", "hand:", "does not hang below the last joint"},
      {"speeds", "[36, 36, 36, 36, 48, 48, 48]", "[36, 36, 48]", "max_speed_deg:", "expected one speed per joint"},
      {"home", "home_key: home", "home_key: ready", "home_key:", "no keyframe 'ready'"},
      {"finger", "act_finger_1, act_finger_2", "act_finger_1, act_finger_9", "fingers:", "no actuator 'act_finger_9'"},
      {"six", "joint_6, joint_7]", "joint_6]", "actuators:", "expected one per joint (6), got 7"},
      {"width", "max_width: 0.10", "max_width: 0.01", "max_width:", "expected 0 < min_width < max_width"},
      {"mjcf", "", "", "mjcf:", "no file 'nosuch.xml'"},
      {"reach", "reach: [0.50, 0.95]", "reach: [0.95, 0.50]", "reach:", "expected [min, max] with 0 < min < max"},
      {"planner_hand", "wrist_radius: 0.045", "wrist_radius: -0.045", "planner_hand:", "wrist_radius: expected a radius above 0"},
      {"planner_hand_key", "wrist_back: 0.30}", "wrist_back: 0.30, wrist: 1}", "planner_hand:", "unknown key 'wrist'"},
  };
  for (const Mistake& m : mistakes) {
    std::string path = Edited(dir, m.tag, m.from, m.to);
    if (m.tag == "mjcf") {
      std::string text = ReadText(path);
      const size_t at = text.find("mjcf: ");
      text.replace(at, text.find('\n', at) - at, "mjcf: nosuch.xml");
      path = WriteFile(path, text);
    }
    const auto [line, message] = ProblemSaying(path, m.says);
    EXPECT_NE(message.find(m.says), std::string::npos) << m.tag << ": " << message;
    EXPECT_EQ(line, LineHolding(path, m.key)) << m.tag << ": " << message;
  }
  EXPECT_EQ(ProblemSaying(Edited(dir, "good", "", ""), "").second, "accepted");  // the unedited one passes
}

// The bundled free test scene with lines added to its robot map (and `rename` for its name B).
std::string ArmScene(const std::string& dir, const std::string& tag, const std::string& robot_lines,
                     const std::string& rename = "B") {
  std::string text = ReadText(DataPath("scenes/free_test.yaml"));
  const std::string base = "  base: [0.0, 0.0]\n";
  text.replace(text.find(base), base.size(), base + robot_lines);
  const std::string b = "name: B,";
  text.replace(text.find(b), b.size(), "name: " + rename + ",");
  return WriteFile(dir + "/" + tag + ".yaml", text);
}

// An arm with its own mesh files (a visual mesh under the compiler's meshdir, beside the MJCF):
// its description passes, and a scene naming it composes with the mesh carried in the model,
// loads, and is written out with the mesh file beside it.
TEST(ArmDescription, AnArmWithMeshesIsComposedWithThem) {
  const std::string dir = TempDir("arm_mesh");
  std::filesystem::create_directories(dir + "/meshes");
  const std::string stl = ReadText(DataPath("assets/scan_can.stl"));
  WriteFile(dir + "/meshes/look.stl", stl);
  std::string xml = ReadText(DataPath("mjcf/j2s7s300.xml"));
  const size_t at = xml.find('>', xml.find("<mujoco model")) + 1;
  xml.insert(at, "\n  <asset><mesh name=\"look\" file=\"look.stl\" scale=\"0.001 0.001 0.001\"/></asset>");
  const std::string compiler = "<compiler ";
  ASSERT_NE(xml.find(compiler), std::string::npos);
  xml.replace(xml.find(compiler), compiler.size(), "<compiler meshdir=\"meshes\" ");
  const std::string hand = "<body name=\"j2s7s300_link_7\"";
  const size_t body = xml.find('>', xml.find(hand)) + 1;
  ASSERT_NE(xml.find(hand), std::string::npos);
  xml.insert(body, "\n<geom type=\"mesh\" mesh=\"look\" contype=\"0\" conaffinity=\"0\" group=\"2\"/>");
  WriteFile(dir + "/meshy.xml", xml);
  std::string text = ReadText(DataPath("mjcf/j2s7s300.yaml"));
  text.replace(text.find("mjcf: j2s7s300.xml"), 18, "mjcf: meshy.xml");
  text.replace(text.find("name: jaco2"), 11, "name: meshy");
  WriteFile(dir + "/meshy.yaml", text);
  EXPECT_EQ(ProblemSaying(dir + "/meshy.yaml", "").second, "accepted");
  const scene::SceneSpec s = scene::LoadScene(ArmScene(dir, "scene", "  description: meshy.yaml\n"));
  const scene::ComposedModel composed = scene::ComposeMjcf(s);
  int carried = 0;
  for (const auto& [name, bytes] : composed.files) {
    if (name.rfind("arm_asset_", 0) != 0) continue;
    ++carried;
    EXPECT_EQ(bytes, stl);
  }
  EXPECT_EQ(carried, 1);
  EXPECT_EQ(composed.xml.find("meshdir"), std::string::npos);
  World world(s);
  EXPECT_EQ(world.model()->nmesh, 1);
  // written out, the composed scene loads in stock MuJoCo from its own folder
  std::filesystem::create_directories(dir + "/out");
  scene::WriteComposedModel(composed, dir + "/out/composed.xml");
  char error[512] = "";
  mjModel* m = mj_loadXML((dir + "/out/composed.xml").c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  if (m != nullptr) mj_deleteModel(m);
}

TEST(ArmDescription, ASceneNamesItsArmAndTheWorldIsComposedWithIt) {
  const std::string dir = TempDir("scene_arm");
  const scene::SceneSpec jaco = scene::LoadScene(ArmScene(dir, "jaco2", "  arm: jaco2\n"));
  EXPECT_EQ(jaco.arm, nullptr);  // the default, named: nothing changes
  EXPECT_EQ(jaco.Arm().name, "jaco2");
  const scene::SceneSpec s = scene::LoadScene(ArmScene(dir, "panda", "  arm: panda\n"));
  ASSERT_NE(s.arm, nullptr);
  EXPECT_EQ(s.Arm().name, "panda");
  World world(s);
  EXPECT_EQ(world.arm().name, "panda");
  EXPECT_GE(world.BodyId("panda_hand"), 0);
  EXPECT_EQ(world.arm_qpos().size(), 7u);
  // the STPIK sees the hand's capsule (the hand is no joint's link: it turns with the last)
  ArmKinematics kin(world);
  int hand = 0;
  for (const ArmCapsule& c : kin.capsules()) {
    if (c.name != "panda_hand_col") continue;
    ++hand;
    EXPECT_EQ(c.link, 7);
  }
  EXPECT_EQ(hand, 1);
  EXPECT_NE(scene::SceneToYaml(s, "").find("  arm: panda\n"), std::string::npos);
  // a user's description, beside the scene
  std::string mine = ReadText(DataPath("mjcf/panda.yaml"));
  mine.replace(mine.find("mjcf: panda.xml"), 15, "mjcf: " + DataPath("mjcf/panda.xml"));
  mine.replace(mine.find("name: panda"), 11, "name: my_arm");
  WriteFile(dir + "/my_arm.yaml", mine);
  const scene::SceneSpec u = scene::LoadScene(ArmScene(dir, "mine", "  description: my_arm.yaml\n"));
  EXPECT_EQ(u.Arm().name, "my_arm");
  EXPECT_NE(scene::SceneToYaml(u, "").find("  description: my_arm.yaml\n"), std::string::npos);
}

TEST(ArmDescription, ASceneIsHeldToItsArmsBand) {
  const std::string dir = TempDir("scene_arm_band");
  // B 0.52 m out: inside the Jaco2's band (0.50 .. 0.95), short of the Panda's (0.55 .. 0.85)
  auto at = [&](const std::string& tag, const std::string& arm) {
    std::string text = ReadText(ArmScene(dir, tag, arm));
    const std::string b = "position: [0.67, 0.0]";
    text.replace(text.find(b), b.size(), "position: [0.52, 0.0]");
    return WriteFile(dir + "/" + tag + ".yaml", text);
  };
  EXPECT_EQ(scene::LoadScene(at("jaco2", "  arm: jaco2\n")).obstacles.size(), 2u);
  const std::string panda = at("panda", "  arm: panda\n");
  try {
    scene::LoadScene(panda);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems().front().line, LineHolding(panda, "name: B"));
    EXPECT_NE(e.problems().front().message.find("0.520 m from the arm base; expected 0.550 to 0.850 m"), std::string::npos)
        << e.what();
  }
}

TEST(ArmDescription, ASceneNamingAnArmWrongIsRefusedAtItsLine) {
  const std::string dir = TempDir("scene_arm_bad");
  auto refused = [](const std::string& path, const std::string& says) {
    try {
      scene::LoadScene(path);
    } catch (const InputError& e) {
      for (const InputProblem& p : e.problems()) {
        if (p.message.find(says) != std::string::npos) return p.line;
      }
      ADD_FAILURE() << e.what();
      return -1;
    }
    ADD_FAILURE() << path << " was accepted";
    return -1;
  };
  const std::string unknown = ArmScene(dir, "unknown", "  arm: ur5\n");
  EXPECT_EQ(refused(unknown, "no bundled arm 'ur5' (expected jaco2 or panda"), LineHolding(unknown, "arm: ur5"));
  const std::string both = ArmScene(dir, "both", "  arm: panda\n  description: x.yaml\n");
  EXPECT_EQ(refused(both, "not both"), LineHolding(both, "description:"));
  const std::string clash = ArmScene(dir, "clash", "  arm: panda\n", "panda_box");
  EXPECT_EQ(refused(clash, "'panda_box': names starting with 'panda_'"), LineHolding(clash, "name: panda_box"));
  // a description's own mistake is named in its own file
  WriteFile(dir + "/broken.yaml", "name: broken\njoints: 7\n");
  try {
    scene::LoadScene(ArmScene(dir, "broken_scene", "  description: broken.yaml\n"));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().front().file, dir + "/broken.yaml");
  }
}

}  // namespace
}  // namespace qtree::sim
