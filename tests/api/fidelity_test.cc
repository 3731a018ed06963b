// Tests for fidelity: the plan's physics questions of free_test at its step and finer.
#include "api/fidelity.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "common/error.h"
#include "test_util.h"

namespace qtree::api {
namespace {

using qtree::testing::DataPath;

// The fidelity options of a study of free_test's plan down to `finest`.
FidelityOptions PlanDownTo(double finest, bool ends_only = false) {
  FidelityOptions o;
  o.plan = true;
  o.finest = finest;
  o.ends_only = ends_only;
  o.quiet = true;
  return o;
}

// Three rungs: 2 ms, then `finer`, then `finer` with the solver tightened (the reference).
void ExpectThreeRungs(const FidelityResult& r, double finer) {
  ASSERT_EQ(r.rungs.size(), 3u);
  EXPECT_DOUBLE_EQ(r.rungs[0].timestep, 0.002);
  EXPECT_DOUBLE_EQ(r.rungs[1].timestep, finer);
  EXPECT_DOUBLE_EQ(r.rungs[1].tolerance, 1e-8);  // the scene's own solver
  EXPECT_DOUBLE_EQ(r.rungs[2].timestep, finer);
  EXPECT_DOUBLE_EQ(r.rungs[2].tolerance, 1e-10);
  EXPECT_EQ(r.rungs[2].noslip_iterations, 6);
}

TEST(FreeTestFidelity, ThePlansQuestionsAtEachRungWithTheirMarginsAndFlips) {
  const Scene scene = Scene::Load(DataPath("scenes/free_test.yaml"));
  const FidelityOptions o = PlanDownTo(0.001);
  const FidelityResult r = StudyFidelity(scene, o);
  ExpectThreeRungs(r, 0.001);
  // the lazy proof asked physics the plan's two moves and one audit question
  ASSERT_EQ(r.questions.size(), 3u);
  int flips = 0, unadjudicated = 0;
  for (const FidelityQuestion& q : r.questions) {
    ASSERT_EQ(q.feasible.size(), 3u);
    flips += q.flips;
    unadjudicated += q.feasible.front() != q.feasible.back();
    if (!q.feasible.front()) continue;
    // a feasible move's slip at every rung, beside its limit
    bool slip = false;
    for (const FidelityTrend& t : q.trends) {
      if (t.name != "slip_mm") continue;
      slip = true;
      EXPECT_DOUBLE_EQ(t.limit, 5.0);
      EXPECT_GT(t.values[0], 0.0);
    }
    EXPECT_TRUE(slip) << q.object;
  }
  EXPECT_EQ(r.flips, flips);
  EXPECT_EQ(r.unadjudicated_flips, unadjudicated);
  EXPECT_EQ(r.rungs[0].feasible, 2);  // B, then the target
  for (size_t k = 1; k < r.rungs.size(); ++k) {
    EXPECT_GT(r.rungs[k].seconds, 0.0) << k;  // simulated again at each finer rung
    EXPECT_GT(r.rungs[k].max_slip_mm, 0.0) << k;
    EXPECT_LT(r.rungs[k].max_slip_mm, 5.0) << k;
  }
  const nlohmann::json j = nlohmann::json::parse(r.ToJson());
  EXPECT_EQ(j["flips"], r.flips);
  EXPECT_EQ(j["unadjudicated_flips"], r.unadjudicated_flips);
  EXPECT_EQ(j["answers"].size(), 3u);
  // the same study, the same JSON
  EXPECT_EQ(StudyFidelity(scene, o).ToJson(), r.ToJson());
}

// The kitchen's beans slip 1.932 / 2.072 / 2.137 / 2.172 mm at 2 / 1 / 0.5 / 0.25 ms: from the
// last three, order log2(0.065 / 0.035) = 0.893 and a zero-step slip 0.035 / (2^0.893 - 1) past
// 2.172 mm, in the direction it grows.
TEST(Extrapolate, RichardsonFromTheLastThreeStepsWhereTheyConverge) {
  FidelityTrend t;
  t.values = {1.932, 2.072, 2.137, 2.172, 1.102};  // the last rung is the reference, not a step
  Extrapolate(&t, 4);
  ASSERT_TRUE(t.monotone);
  EXPECT_NEAR(t.order, std::log2(0.065 / 0.035), 1e-9);
  EXPECT_NEAR(t.extrapolated, 2.172 + 0.035 / (std::pow(2.0, t.order) - 1.0), 1e-9);
  EXPECT_GT(t.extrapolated, 2.172);
  FidelityTrend diverging;
  diverging.values = {1.0, 1.1, 1.3};  // the differences grow: no order to read
  Extrapolate(&diverging, 3);
  EXPECT_FALSE(diverging.monotone);
  FidelityTrend two;
  two.values = {1.0, 1.1};
  Extrapolate(&two, 2);
  EXPECT_FALSE(two.monotone);
}

// --ends-only: the scene's step, the finest alone (no step between), then the reference; no
// order without three steps.
TEST(FreeTestFidelity, TheLaddersEndsOnly) {
  const FidelityResult r = StudyFidelity(Scene::Load(DataPath("scenes/free_test.yaml")), PlanDownTo(0.0005, true));
  ExpectThreeRungs(r, 0.0005);
  for (const FidelityQuestion& q : r.questions) {
    ASSERT_EQ(q.feasible.size(), 3u);
    for (const FidelityTrend& t : q.trends) EXPECT_FALSE(t.monotone) << q.object << " " << t.name;
  }
  EXPECT_EQ(r.rungs[0].feasible, 2);
  EXPECT_EQ(r.rungs[1].feasible, 2);
}

TEST(FreeTestFidelity, ALadderFinerThanTheSceneIsRequired) {
  const Scene scene = Scene::Load(DataPath("scenes/free_test.yaml"));
  FidelityOptions o;
  o.finest = 0.004;
  EXPECT_THROW(StudyFidelity(scene, o), InputError);
  o.finest = 0.0;
  EXPECT_THROW(StudyFidelity(scene, o), InputError);
}

}  // namespace
}  // namespace qtree::api
