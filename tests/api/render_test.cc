// Tests for render.
// The render draws planning's records: the same pixels as a render that simulates the plan
// again, with any thread count; captions; the plot of a bench.
#include "api/render.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

#include "api/bench.h"
#include "api/frames.h"
#include "api/internal.h"
#include "api/plan.h"
#include "common/files.h"
#include "oracle/physics_oracle.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::api {
namespace {

namespace fs = std::filesystem;
using qtree::testing::DataPath;
using qtree::testing::TempDir;

// Every file of a folder, by name, with its bytes.
std::map<std::string, std::string> Files(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = ReadFile(e.path().string());
  return out;
}

TEST(RenderRecords, ARenderFromRecordsMatchesARenderFromSimulationPixelForPixel) {
  const std::string scene_path = DataPath("scenes/free_test.yaml");
  const scene::SceneSpec s = scene::LoadScene(scene_path);
  motion::RelocationOptions options = motion::RelocationOptions();
  options.record_fps = 10;
  oracle::PhysicsOracle oracle(s, options, 1);
  const taskplan::Sequence plan = {"B", s.target.name};
  ASSERT_TRUE(oracle.Ask({}, "B").feasible);
  ASSERT_TRUE(oracle.Ask({"B"}, s.target.name).feasible);
  ASSERT_NE(oracle.RecordOf(plan), nullptr);
  EXPECT_FALSE(oracle.RecordOf(plan)->frames.empty());
  const std::string dir = TempDir("render_records");
  PlanResult made;
  made.search = true;
  made.found = true;
  made.scene = scene_path;
  made.sequence = plan;
  made.steps = StepsOf(&oracle, plan);
  nlohmann::ordered_json plan_json = nlohmann::ordered_json::parse(made.ToJson());
  WriteText(dir + "/plan.json", plan_json.dump(2));

  const Scene scene = Scene::Load(scene_path);
  RenderOptions args;
  args.fps = 10;
  args.width = 160;
  args.height = 120;
  EXPECT_EQ(RenderWithOracle(scene, dir + "/plan.json", dir + "/records", args, &oracle).simulated, 0);
  EXPECT_EQ(RenderWithOracle(scene, dir + "/plan.json", dir + "/simulated", args, nullptr).simulated, 2);
  args.threads = 1;
  EXPECT_EQ(Render(scene, dir + "/plan.json", dir + "/one_thread", args).frames,
            Render(scene, made, dir + "/from_result", args).frames);

  auto records = Files(dir + "/records"), simulated = Files(dir + "/simulated");
  const auto one_thread = Files(dir + "/one_thread");
  // the reports differ only in how many moves were simulated again
  const auto report_r = nlohmann::json::parse(records.at("plan.json"));
  const auto report_s = nlohmann::json::parse(simulated.at("plan.json"));
  EXPECT_EQ(report_r.at("simulated_steps"), 0);
  EXPECT_EQ(report_s.at("simulated_steps"), 2);
  EXPECT_EQ(report_r.at("frames"), report_s.at("frames"));
  EXPECT_EQ(simulated, one_thread);  // any thread count, the same bytes
  records.erase("plan.json");
  simulated.erase("plan.json");
  ASSERT_GT(records.size(), 20u);
  EXPECT_TRUE(records.count("overview.png") == 1 && records.count("keyframes.png") == 1);
  EXPECT_EQ(records, simulated);
  // frames: the start, every recorded frame of the two moves, the end
  int frames = 0;
  for (const auto& [name, bytes] : records) frames += name.rfind("frame_", 0) == 0;
  const size_t recorded = oracle.RecordOf({"B"})->frames.size() + oracle.RecordOf(plan)->frames.size();
  EXPECT_EQ(static_cast<size_t>(frames), recorded + 2);
  EXPECT_EQ(report_r.at("frames"), frames);
}

// Only the frames of a folder, by name.
std::map<std::string, std::string> Frames(const std::string& dir) {
  std::map<std::string, std::string> out = Files(dir);
  for (auto it = out.begin(); it != out.end();) it = it->first.rfind("frame_", 0) == 0 ? std::next(it) : out.erase(it);
  return out;
}

// The names of the frames of `a` missing from `b` or with other bytes there.
std::vector<std::string> FramesDiffering(const std::map<std::string, std::string>& a,
                                         const std::map<std::string, std::string>& b) {
  std::vector<std::string> out;
  for (const auto& [name, bytes] : a) {
    auto it = b.find(name);
    if (it == b.end() || it->second != bytes) out.push_back(name);
  }
  return out;
}

TEST(RenderAhead, FramesDrawnWhileThePlanIsVerifiedAreTheFramesOfTheDrawingAfterIt) {
  const std::string scene_path = DataPath("scenes/free_test.yaml");
  const Scene scene = Scene::Load(scene_path);
  const scene::SceneSpec& s = scene.spec();
  motion::RelocationOptions options;
  options.record_fps = 10;
  oracle::PhysicsOracle oracle(s, options, 1);
  const taskplan::Sequence plan = {"B", s.target.name};
  ASSERT_TRUE(oracle.Ask({}, "B").feasible);
  ASSERT_TRUE(oracle.Ask({"B"}, s.target.name).feasible);
  const std::vector<PlanStep> steps = StepsOf(&oracle, plan);
  RenderOptions args;
  args.fps = 10;
  args.width = 160;
  args.height = 120;
  args.quiet = true;
  const std::string dir = TempDir("frames_ahead");
  const RenderResult after = RenderSteps(scene, plan, steps, "the plan", dir + "/after", args, &oracle);
  EXPECT_EQ(after.drawn_ahead, 0);

  // offered move by move, first as part of a longer candidate that the verification gave up
  RenderResult ahead_r;
  {
    FramesAhead ahead(s, args, dir + "/ahead");
    ahead.Offer({"B", "C", s.target.name}, {*oracle.RecordOf({"B"})});
    ahead.Offer(plan, {*oracle.RecordOf({"B"})});
    ahead.Offer(plan, {*oracle.RecordOf({"B"}), *oracle.RecordOf(plan)});
    ahead_r = RenderSteps(scene, plan, steps, "the plan", dir + "/ahead", args, &oracle, &ahead);
  }
  EXPECT_EQ(ahead_r.frames, after.frames);
  EXPECT_EQ(ahead_r.drawn_ahead, after.frames);  // the start, both moves and the end
  const auto frames_after = Frames(dir + "/after");
  ASSERT_EQ(frames_after.size(), static_cast<size_t>(after.frames));
  EXPECT_EQ(Frames(dir + "/ahead").size(), frames_after.size());
  EXPECT_EQ(FramesDiffering(Frames(dir + "/ahead"), frames_after), std::vector<std::string>{});
  EXPECT_EQ(ReadFile(dir + "/ahead/keyframes.png"), ReadFile(dir + "/after/keyframes.png"));

  // frames of another plan are dropped and drawn again
  {
    FramesAhead ahead(s, args, dir + "/other");
    ahead.Offer({"B", "C", s.target.name}, {*oracle.RecordOf({"B"})});
    const RenderResult other = RenderSteps(scene, plan, steps, "the plan", dir + "/other", args, &oracle, &ahead);
    EXPECT_EQ(other.drawn_ahead, 0);
  }
  EXPECT_EQ(Frames(dir + "/other").size(), frames_after.size());
  EXPECT_EQ(FramesDiffering(Frames(dir + "/other"), frames_after), std::vector<std::string>{});
}

TEST(RenderRecords, RecordedFramesFollowThePhasesOfAMoveInOrder) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  motion::RelocationOptions options = motion::RelocationOptions();
  options.record_fps = 10;
  oracle::PhysicsOracle oracle(s, options, 1);
  ASSERT_TRUE(oracle.Ask({}, "B").feasible);
  const motion::MotionRecord& r = *oracle.RecordOf({"B"});
  EXPECT_DOUBLE_EQ(r.fps, 10.0);
  std::vector<motion::Phase> seen;
  double last = -1.0;
  for (const motion::RecordedFrame& f : r.frames) {
    EXPECT_GT(f.time, last);  // one frame a frame time, in time order
    if (last >= 0.0) {
      EXPECT_LT(f.time - last, 0.1 + 0.003);
    }
    last = f.time;
    if (seen.empty() || seen.back() != f.phase) seen.push_back(f.phase);
    EXPECT_EQ(f.values.size(), r.qpos_index.size());
  }
  const std::vector<motion::Phase> expected = {motion::Phase::kApproach, motion::Phase::kGrasp,
                                               motion::Phase::kLift, motion::Phase::kCarry,
                                               motion::Phase::kPlace, motion::Phase::kRetreat,
                                               motion::Phase::kHome};
  EXPECT_EQ(seen, expected);
}

// The records go through the persistent cache unchanged, and a malformed one is ignored.
TEST(RenderRecords, RecordsSurviveThePersistentCache) {
  const scene::SceneSpec s = scene::LoadScene(DataPath("scenes/free_test.yaml"));
  motion::RelocationOptions options = motion::RelocationOptions();
  options.record_fps = 10;
  const std::string path = TempDir("record_cache") + "/cache.json";
  oracle::PhysicsOracle first(s, options, 1);
  ASSERT_TRUE(first.Ask({}, "B").feasible);
  first.SaveCache(path);
  oracle::PhysicsOracle second(s, options, 1);
  EXPECT_EQ(second.LoadCache(path), 1);
  const motion::MotionRecord* a = first.RecordOf({"B"});
  const motion::MotionRecord* b = second.RecordOf({"B"});
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(second.computed_calls(), 0);
  EXPECT_EQ(a->qpos_index, b->qpos_index);
  EXPECT_EQ(a->end, b->end);
  EXPECT_EQ(a->destination, b->destination);
  ASSERT_EQ(a->frames.size(), b->frames.size());
  for (size_t i = 0; i < a->frames.size(); ++i) {
    EXPECT_EQ(a->frames[i].time, b->frames[i].time);
    EXPECT_EQ(a->frames[i].phase, b->frames[i].phase);
    EXPECT_EQ(a->frames[i].values, b->frames[i].values);
  }
  // an edited record (its coordinates cut short) is not drawn
  nlohmann::json j = nlohmann::json::parse(ReadFile(path));
  j["extra"]["records"][0]["values"] = "AAAA";
  WriteText(path, j.dump());
  oracle::PhysicsOracle third(s, options, 1);
  EXPECT_EQ(third.LoadCache(path), 1);
  EXPECT_EQ(third.RecordOf({"B"}), nullptr);
}

TEST(RenderRecords, TheCaptionNamesTheStepTheObjectAndThePhase) {
  EXPECT_EQ(RenderCaption(1, 6, "O6", "carry"), "step 2 of 6: O6\ncarry");
  EXPECT_EQ(RenderCaption(0, 1, "target", "approach"), "step 1 of 1: target\napproach");
  EXPECT_EQ(RenderCaption(6, 6, "", "start"), "plan done: 6 moves");
  EXPECT_EQ(RenderCaption(0, 0, "", "start"), "the scene");
}

TEST(BenchPlot, APlotIsDrawnFromASmallBench) {
  const std::string dir = TempDir("bench_plot");
  BenchOptions a;
  a.quiet = true;
  a.runs = 2;
  a.policies = {"heg", "search"};
  a.csv = dir + "/runs.csv";
  a.plot = dir + "/fig.png";
  a.threads = 1;
  const std::string png = a.plot;
  EXPECT_FALSE(Bench(Problem::LoadSynthetic(DataPath("scenes/synthetic/paper_n5.yaml")), a).limited());
  const std::string bytes = ReadFile(png);
  ASSERT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  // the width and height in the IHDR chunk: a figure, not an icon
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_GT(be32(16), 800);
  EXPECT_GT(be32(20), 300);
  EXPECT_NE(ReadFile(dir + "/runs.csv").find("search,2,"), std::string::npos);
}

}  // namespace
}  // namespace qtree::api
