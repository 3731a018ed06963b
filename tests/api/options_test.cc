// Tests for options.
#include "api/options.h"

#include "api/fields_json.h"
#include "api/scene.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "common/error.h"

namespace qtree::api {
namespace {

TEST(Options, AFileSetsTheFieldsItNamesAndKeepsTheOthers) {
  PlanOptions o;
  ReadOptionsText("policy: search\nseed: 7\nno_physics: true\nmax_episodes: 300\n", "opts.yaml", &o);
  EXPECT_EQ(o.policy, "search");
  EXPECT_EQ(o.seed, 7u);
  EXPECT_TRUE(o.no_physics);
  EXPECT_EQ(o.max_episodes, 300);
  EXPECT_EQ(o.oracle_threads, PlanOptions().oracle_threads);
}

TEST(Options, JsonWrittenReadsBackToTheSameOptions) {
  BenchOptions o;
  o.runs = 3;
  o.policies = {"heg", "search"};
  o.beta = 0.25;
  BenchOptions back;
  ReadOptionsText(OptionsToJson(o), "o.json", &back);
  EXPECT_EQ(OptionsToJson(back), OptionsToJson(o));
  EXPECT_EQ(back.policies, o.policies);
  EXPECT_EQ(back.runs, 3);
}

TEST(Options, AnUnknownKeyAndAWrongTypeAreRefusedWithTheirLines) {
  PlanOptions o;
  try {
    ReadOptionsText("seed: 3\npolcy: search\nmax_episodes: many\n", "bad.yaml", &o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u);
    EXPECT_EQ(e.problems()[0].line, 3);
    EXPECT_NE(e.problems()[0].message.find("max_episodes: expected an integer"), std::string::npos);
    EXPECT_EQ(e.problems()[1].line, 2);
    EXPECT_NE(e.problems()[1].message.find("unknown option 'polcy'"), std::string::npos);
  }
  EXPECT_EQ(o.seed, 1u);  // nothing taken from a refused file
}

// The option an error names, "" when Validate accepted the options.
template <class Options>
std::string BadOption(const Options& o) {
  try {
    o.Validate();
  } catch (const OptionError& e) {
    return e.option();
  }
  return "";
}

// Whether `name` is one of the struct's fields.
template <class Options>
bool IsField(const std::string& name) {
  bool found = false;
  auto visit = [&](const char* field, auto, const char*) { found = found || name == field; };
  Options::Fields(visit);
  return found;
}

TEST(Options, ValidateNamesTheBadFieldAsOneOfItsFields) {
  const std::vector<std::pair<std::string, void (*)(PlanOptions&)>> plan = {
      {"policy", [](PlanOptions& o) { o.policy = "greedy"; }},
      {"max_episodes", [](PlanOptions& o) { o.policy = "heg", o.max_episodes = 0; }},
      {"beta", [](PlanOptions& o) { o.beta = -1.0; }},
      {"steady_episodes", [](PlanOptions& o) { o.steady_episodes = 0; }},
      {"steady_test", [](PlanOptions& o) { o.steady_test = "x"; }},
      {"rnd_reading", [](PlanOptions& o) { o.rnd_reading = "x"; }},
      {"update_order", [](PlanOptions& o) { o.update_order = "x"; }},
      {"analysis_batches", [](PlanOptions& o) { o.analysis_batches = "x"; }},
      {"tree_depth", [](PlanOptions& o) { o.tree_depth = 0; }},
      {"lazy", [](PlanOptions& o) { o.lazy = true; }},
      {"proof", [](PlanOptions& o) { o.proof = "x"; }},
      {"oracle_threads", [](PlanOptions& o) { o.oracle_threads = 65; }},
      {"adjudicate_band", [](PlanOptions& o) { o.adjudicate_band = 2.0; }},
      {"reference_step", [](PlanOptions& o) { o.reference_step = 1.0; }},
      {"time_limit", [](PlanOptions& o) { o.time_limit = -1.0; }},
      {"memory_limit", [](PlanOptions& o) { o.memory_limit = 0.5; }},
      {"count_optimal", [](PlanOptions& o) { o.policy = "heg", o.count_optimal = true; }},
  };
  EXPECT_EQ(BadOption(PlanOptions()), "");
  for (const auto& [name, spoil] : plan) {
    PlanOptions o;
    spoil(o);
    EXPECT_EQ(BadOption(o), name);
    EXPECT_TRUE(IsField<PlanOptions>(name)) << name;
  }
  BenchOptions b;
  b.policies = {"heg", "nosuch"};
  EXPECT_EQ(BadOption(b), "policies");
  RenderOptions r;
  r.height = 8;
  EXPECT_EQ(BadOption(r), "height");
  FidelityOptions f;
  f.finest = 0.0;
  EXPECT_EQ(BadOption(f), "finest");
  RelocateOptions q;
  q.record_fps = 500;
  EXPECT_EQ(BadOption(q), "record_fps");
  // the command line's spelling by default
  PlanOptions o;
  o.tree_depth = 0;
  try {
    o.Validate();
    FAIL() << "expected OptionError";
  } catch (const OptionError& e) {
    EXPECT_STREQ(e.what(), "--tree-depth: expected 1 to 64");
  }
}

TEST(Options, AFilesBadValueIsNamedAsItsKeyAtItsLine) {
  RenderOptions r;
  try {
    ReadOptionsText("width: 320\n\nfps: 500\n", "r.yaml", &r);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, "r.yaml");
    EXPECT_EQ(e.problems()[0].line, 3);
    EXPECT_EQ(e.problems()[0].message, "fps: expected 1 to 120");
  }
  EXPECT_EQ(r.width, RenderOptions().width);  // nothing taken from a refused file
}

// A result's JSON from its field list: every field, in the list's order, nested lists of
// structs as arrays of objects, and nothing else.
TEST(FieldsJson, WritesEveryFieldOfTheListInItsOrder) {
  SceneReport r;
  r.scene = "s";
  r.obstacles = 2;
  r.objects.resize(2);
  r.objects[1].name = "O1";
  r.objects[1].touching = {"world"};
  const nlohmann::ordered_json j = FieldsJson(r);
  std::vector<std::string> names, keys;
  auto visit = [&](const char* name, auto, const char*) { names.push_back(name); };
  SceneReport::Fields(visit);
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, names);
  EXPECT_EQ(j["scene"], "s");
  EXPECT_EQ(j["obstacles"], 2);
  ASSERT_TRUE(j["objects"].is_array());
  ASSERT_EQ(j["objects"].size(), 2u);
  EXPECT_EQ(j["objects"][1]["name"], "O1");
  EXPECT_EQ(j["objects"][1]["touching"], nlohmann::ordered_json::array({"world"}));
  size_t resting_fields = 0;
  auto count = [&](const char*, auto, const char*) { ++resting_fields; };
  RestingObject::Fields(count);
  EXPECT_EQ(j["objects"][0].size(), resting_fields);
  EXPECT_EQ(nlohmann::ordered_json::parse(r.ToJson()), j);  // what scene check --json prints
}

}  // namespace
}  // namespace qtree::api
