// Tests for perturbed worlds.
#include "scene/perturb.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/format.h"
#include "scene/mjcf_composer.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::scene {
namespace {

using qtree::testing::DataPath;

SceneSpec Kitchen() { return LoadScene(DataPath("scenes/kitchen.yaml")); }

TEST(Perturb, TheSameSeedDrawsTheSameWorldAndAnotherSeedAnother) {
  const SceneSpec s = Kitchen();
  const SceneSpec a = PerturbScene(s, 7), b = PerturbScene(s, 7), c = PerturbScene(s, 8);
  EXPECT_EQ(SceneToYaml(a, ""), SceneToYaml(b, ""));
  EXPECT_EQ(ComposeMjcf(a).xml, ComposeMjcf(b).xml);
  EXPECT_NE(ComposeMjcf(a).xml, ComposeMjcf(c).xml);
  EXPECT_EQ(a.name, s.name + "-w7");
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].friction, b.obstacles[i].friction);  // bit for bit
    EXPECT_EQ(a.obstacles[i].xy, b.obstacles[i].xy);
  }
}

TEST(Perturb, APerturbationOfZeroIsTheNominalWorldByteForByte) {
  const SceneSpec s = Kitchen();
  const SceneSpec w = PerturbScene(s, 7, 0.0);
  EXPECT_EQ(w.name, s.name);
  EXPECT_EQ(SceneToYaml(w, ""), SceneToYaml(s, ""));
  const ComposedModel a = ComposeMjcf(w), b = ComposeMjcf(s);
  EXPECT_EQ(a.xml, b.xml);
  EXPECT_EQ(a.files, b.files);
}

// Over many seeds every draw stays in its range about the nominal, and the draws span it.
TEST(Perturb, EachDrawStaysInItsRangeAndTheDrawsSpanIt) {
  const SceneSpec s = Kitchen();
  const UncertaintySpec& u = s.uncertainty;  // the defaults: the kitchen states none
  ASSERT_FALSE(u.given);
  double f_lo = 9, f_hi = 0, m_lo = 9, m_hi = 0, dxy = 0, dyaw = 0, dz = 0, c_lo = 9, c_hi = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    const SceneSpec w = PerturbScene(s, seed);
    const double dtable = w.table.height - s.table.height;
    EXPECT_LE(std::abs(dtable), u.table_height + 1e-12);
    dz = std::max(dz, std::abs(dtable));
    c_lo = std::min(c_lo, w.physics.contact_time_scale);
    c_hi = std::max(c_hi, w.physics.contact_time_scale);
    const std::vector<const ObjectSpec*> nominal = s.Objects(), drawn = w.Objects();
    ASSERT_EQ(nominal.size(), drawn.size());
    for (size_t i = 0; i < nominal.size(); ++i) {
      const double f = drawn[i]->friction / nominal[i]->friction, m = drawn[i]->mass / nominal[i]->mass;
      EXPECT_GE(f, u.friction[0] - 1e-12);
      EXPECT_LE(f, u.friction[1] + 1e-12);
      EXPECT_GE(m, u.mass[0] - 1e-12);
      EXPECT_LE(m, u.mass[1] + 1e-12);
      f_lo = std::min(f_lo, f), f_hi = std::max(f_hi, f), m_lo = std::min(m_lo, m), m_hi = std::max(m_hi, m);
      for (int k = 0; k < 2; ++k) {
        const double d = std::abs(drawn[i]->xy[k] - nominal[i]->xy[k]);
        EXPECT_LE(d, u.position + 1e-12);
        dxy = std::max(dxy, d);
      }
      dyaw = std::max(dyaw, std::abs(drawn[i]->yaw - nominal[i]->yaw));
      EXPECT_EQ(drawn[i]->name, nominal[i]->name);
      EXPECT_EQ(drawn[i]->height, nominal[i]->height);  // the shapes are the file's
    }
  }
  EXPECT_LT(f_lo, 0.75);
  EXPECT_GT(f_hi, 1.25);
  EXPECT_LT(m_lo, 0.83);
  EXPECT_GT(m_hi, 1.17);
  EXPECT_GT(dxy, 0.8 * u.position);
  EXPECT_GT(dyaw, 0.8 * u.yaw);
  EXPECT_LE(dyaw, u.yaw + 1e-12);
  EXPECT_GT(dz, 0.8 * u.table_height);
  EXPECT_GE(c_lo, 1.0 - u.contact - 1e-12);
  EXPECT_LE(c_hi, 1.0 + u.contact + 1e-12);
  EXPECT_LT(c_lo, 0.95);
  // the contacts' time constants reach the composed pairs
  const SceneSpec w = PerturbScene(s, 3);
  EXPECT_NE(w.physics.contact_time_scale, 1.0);
  EXPECT_NE(ComposeMjcf(w).xml.find("solref=\"" + Format("%.9g", 0.02 * w.physics.contact_time_scale) + " 1\""), std::string::npos);
}

// A scene's own uncertainty sets the ranges; scale widens them about the nominal.
TEST(Perturb, TheScenesUncertaintySetsTheRangesAndScaleWidensThem) {
  SceneSpec s = Kitchen();
  s.uncertainty.friction = {1.0, 1.0};
  s.uncertainty.position = 0.0;
  const SceneSpec w = PerturbScene(s, 5);
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    EXPECT_EQ(w.obstacles[i].friction, s.obstacles[i].friction);
    EXPECT_EQ(w.obstacles[i].xy, s.obstacles[i].xy);
    EXPECT_NE(w.obstacles[i].mass, s.obstacles[i].mass);
  }
  const SceneSpec wide = PerturbScene(Kitchen(), 5, 2.0), narrow = PerturbScene(Kitchen(), 5, 1.0);
  const double nominal = Kitchen().target.mass;
  EXPECT_NEAR(wide.target.mass - nominal, 2.0 * (narrow.target.mass - nominal), 1e-12);
}

}  // namespace
}  // namespace qtree::scene
