// Tests for mjcf_composer.
#include "scene/mjcf_composer.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <map>
#include <string>

#include "common/error.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::scene {
namespace {

using qtree::testing::DataPath;

// The composed model's explicit contact pairs: "geom1|geom2" -> the pair's five friction
// coefficients as written.
std::map<std::string, std::string> Pairs(const ComposedModel& model) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(model.xml.c_str()), tinyxml2::XML_SUCCESS);
  std::map<std::string, std::string> pairs;
  const tinyxml2::XMLElement* contact = doc.RootElement()->FirstChildElement("contact");
  for (const tinyxml2::XMLElement* p = contact ? contact->FirstChildElement("pair") : nullptr; p != nullptr;
       p = p->NextSiblingElement("pair")) {
    pairs[std::string(p->Attribute("geom1")) + "|" + p->Attribute("geom2")] = p->Attribute("friction");
  }
  return pairs;
}

double Sliding(const std::string& friction) { return std::stod(friction.substr(0, friction.find(' '))); }

TEST(SurfaceFriction, IsTheGeometricMeanOfTheTwoSurfaces) {
  EXPECT_DOUBLE_EQ(SurfaceFriction(1.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(SurfaceFriction(0.5, 0.5), 0.5);  // a surface against its own kind
  EXPECT_NEAR(SurfaceFriction(0.05, 2.0), std::sqrt(0.1), 1e-12);
  EXPECT_DOUBLE_EQ(SurfaceFriction(0.3, 2.0), SurfaceFriction(2.0, 0.3));
  EXPECT_LT(SurfaceFriction(0.2, 2.0), SurfaceFriction(0.3, 2.0));  // lower on either side, lower
}

// Every contact class an object meets when a move succeeds is paired with its own coefficient,
// from the object's surface and the other's: the hand's six pads (2, the arm model's), the
// table top (the scene's), its neighbours.
TEST(ComposeMjcf, AnObjectsFrictionReachesThePadsTheTableAndItsNeighbours) {
  SceneSpec s = LoadScene(DataPath("scenes/free_test.yaml"));
  for (ObjectSpec* o : s.MutableObjects()) {
    if (o->name != "B") continue;
    o->friction = 0.3;
    o->xy = {0.715, 0.0};  // 1.7 cm between its footprint's circle and the target's
  }
  s.table.friction = 0.5;
  const std::map<std::string, std::string> pairs = Pairs(ComposeMjcf(s));
  int pads = 0;
  for (const auto& [names, friction] : pairs) {
    if (names.rfind("B|finger", 0) != 0) continue;
    ++pads;
    EXPECT_NEAR(Sliding(friction), std::sqrt(0.3 * 2.0), 1e-6) << names;
  }
  EXPECT_EQ(pads, 6);
  ASSERT_EQ(pairs.count("B|table_top"), 1u);
  EXPECT_NEAR(Sliding(pairs.at("B|table_top")), std::sqrt(0.3 * 0.5), 1e-6);
  ASSERT_EQ(pairs.count("target|table_top"), 1u);
  EXPECT_NEAR(Sliding(pairs.at("target|table_top")), std::sqrt(0.5), 1e-6);
  // B stands beside the target: neighbours; A is 40 cm away from both
  ASSERT_EQ(pairs.count("target|B"), 1u);
  EXPECT_NEAR(Sliding(pairs.at("target|B")), std::sqrt(0.3), 1e-6);
  EXPECT_EQ(pairs.count("target|A"), 0u);
}

// A grip's compliance is the pads' (the arm model's finger class, 0.005 s): a pad pair takes
// their time constant, not a mean with the object's; the table pair the mean of both (0.02 s).
TEST(ComposeMjcf, AGripIsAsStiffAsThePads) {
  const ComposedModel model = ComposeMjcf(LoadScene(DataPath("scenes/free_test.yaml")));
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(model.xml.c_str()), tinyxml2::XML_SUCCESS);
  int pads = 0, table = 0;
  for (const tinyxml2::XMLElement* p = doc.RootElement()->FirstChildElement("contact")->FirstChildElement("pair");
       p != nullptr; p = p->NextSiblingElement("pair")) {
    const std::string other = p->Attribute("geom2");
    const double time_constant = std::stod(p->Attribute("solref"));
    if (other.rfind("finger", 0) == 0) {
      ++pads;
      EXPECT_DOUBLE_EQ(time_constant, 0.005) << p->Attribute("geom1") << "|" << other;
    } else if (other == "table_top") {
      ++table;
      EXPECT_DOUBLE_EQ(time_constant, 0.02) << p->Attribute("geom1");
    }
  }
  EXPECT_EQ(pads, 6 * static_cast<int>(LoadScene(DataPath("scenes/free_test.yaml")).Objects().size()));
  EXPECT_GT(table, 0);
}

// The pairs grow with the objects (times the pads), not with the objects squared.
TEST(ComposeMjcf, APairPerObjectAndPadNotPerTwoObjects) {
  const SceneSpec s = GenerateScene(60, 7);
  const size_t n = s.Objects().size();
  const size_t pairs = Pairs(ComposeMjcf(s)).size();
  EXPECT_GE(pairs, n * 7);       // six pads and the table each
  EXPECT_LT(pairs, n * 7 + 6 * n);  // and a few neighbours, far from n^2 / 2
}

// A fixed object on the fixed table: no pair (neither body moves).
TEST(ComposeMjcf, NoPairOfTwoBodiesThatNeverMove) {
  SceneSpec s = LoadScene(DataPath("scenes/free_test.yaml"));
  for (ObjectSpec* o : s.MutableObjects()) {
    if (o->name == "A") o->fixed = true;
  }
  const std::map<std::string, std::string> pairs = Pairs(ComposeMjcf(s));
  EXPECT_EQ(pairs.count("A|table_top"), 0u);
  EXPECT_EQ(pairs.count("B|table_top"), 1u);
  EXPECT_EQ(pairs.count("A|finger_1_col"), 1u);  // the hand still meets it
}

TEST(LoadScene, TheTablesFrictionIsReadAndChecked) {
  const std::string dir = qtree::testing::TempDir("table_friction");
  const std::string base = qtree::testing::ReadText(DataPath("scenes/free_test.yaml"));
  std::string text = base;
  text.replace(text.find("  height: 0.7\n"), 13, "  height: 0.7\n  friction: 0.4");
  EXPECT_DOUBLE_EQ(LoadScene(qtree::testing::WriteFile(dir + "/ok.yaml", text)).table.friction, 0.4);
  EXPECT_DOUBLE_EQ(LoadScene(DataPath("scenes/free_test.yaml")).table.friction, 1.0);
  text = base;
  text.replace(text.find("  height: 0.7\n"), 13, "  height: 0.7\n  friction: 0.01");
  const std::string bad = qtree::testing::WriteFile(dir + "/bad.yaml", text);
  try {
    LoadScene(bad);
    FAIL() << "a table friction of 0.01 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("table.friction"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace qtree::scene
