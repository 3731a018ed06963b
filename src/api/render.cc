// Drawing plans: frames, keyframes, the overview, a video.
#include "api/render.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "api/frames.h"
#include "api/plan.h"
#include "api/internal.h"
#include "api/plan_support.h"
#include "api/plan_file.h"
#include "api/util.h"
#include "common/error.h"
#include "common/files.h"
#include "common/format.h"
#include "common/interrupt.h"
#include "oracle/physics_oracle.h"
#include "oracle/plan_records.h"
#include "render/framing.h"
#include "render/png_pool.h"
#include "render/renderer.h"
#include "scene/mjcf_composer.h"
#include "scene/scene_loader.h"
#include "sim/world.h"

namespace qtree::api {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using oracle::PhysicsOracle;

// What one drawing is given: the options, where the plan came from, where it goes.
struct RenderArgs : RenderOptions {
  std::string scene;    // the scene's file, in messages
  std::string plan;     // the plan's file (or label), in messages
  std::string out_dir;
};

// Refuses bad options before any work.
void CheckRenderArgs(const RenderArgs& args) {
  args.Validate();
  if (!args.video.empty() && FindProgram("ffmpeg").empty()) {
    throw InputError("--video: ffmpeg is not installed");
  }
}

// Encodes the frames of `dir` into an MP4 with ffmpeg, started without a shell.
void EncodeVideo(const fs::path& dir, int fps, const std::string& video) {
  const int rc = RunProgram({FindProgram("ffmpeg"), "-loglevel", "error", "-y", "-framerate", std::to_string(fps),
                             "-i", (dir / "frame_%05d.png").string(), "-pix_fmt", "yuv420p", video});
  if (rc != 0) throw InputError({InputProblem{video, 0, 0, "ffmpeg failed (exit " + std::to_string(rc) + ")"}});
}

// The frames of every move of the plan (see oracle::PlanRecords).
std::vector<motion::MotionRecord> RecordsOf(const scene::SceneSpec& s, const taskplan::Sequence& sequence,
                                            const RenderArgs& args, const PhysicsOracle* oracle, int* simulated) {
  return oracle::PlanRecords(s, sequence, args.fps, oracle, args.plan, args.scene, args.quiet, simulated);
}

}  // namespace

void CheckReplayMatches(const nlohmann::ordered_json& plan, size_t k, const sim::World& world, const scene::SceneSpec& s,
                        const std::string& plan_path) {
  if (!plan.contains("steps") || plan["steps"].size() <= k) return;
  const auto& recorded = plan["steps"][k]["positions"];
  for (const auto& [name, p] : motion::ObjectPositions(world, s)) {
    if (!recorded.contains(name)) continue;
    const auto q = recorded[name].get<std::vector<double>>();
    const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    if (d > 1e-4) {
      throw InputError({InputProblem{plan_path, 0, 0,
                                     "the replay diverged from the plan at step " + std::to_string(k + 1) +
                                         ": " + name + " is " + std::to_string(d * 1e3) +
                                         " mm from where planning put it"}});
    }
  }
}

std::string RenderCaption(size_t step, size_t steps, const std::string& object, const std::string& phase) {
  if (step >= steps) return steps == 0 ? "the scene" : "plan done: " + std::to_string(steps) + " moves";
  return "step " + std::to_string(step + 1) + " of " + std::to_string(steps) + ": " + object + "\n" + phase;
}

namespace {

// The top view: where each moved object went, numbered in the plan's order, on the final state.
render::Image Overview(const scene::SceneSpec& s, const taskplan::Sequence& sequence,
                       const std::vector<motion::MotionRecord>& moves, sim::World& w, int size) {
  render::Decorations d = Highlights(s, "");
  const std::array<std::array<float, 4>, 6> colours = {{{0.9f, 0.3f, 0.1f, 1}, {0.1f, 0.4f, 0.9f, 1},
                                                       {0.8f, 0.1f, 0.7f, 1}, {0.1f, 0.7f, 0.7f, 1},
                                                       {0.9f, 0.7f, 0.1f, 1}, {0.4f, 0.2f, 0.8f, 1}}};
  for (size_t k = 0; k < moves.size(); ++k) {
    const int body = w.BodyId(sequence[k]);
    const int adr = w.model()->jnt_qposadr[w.model()->body_jntadr[body]];
    const auto at = std::find(moves[k].qpos_index.begin(), moves[k].qpos_index.end(), adr);
    if (at == moves[k].qpos_index.end()) continue;
    const size_t i = static_cast<size_t>(at - moves[k].qpos_index.begin());
    render::Decorations::Polyline line;
    line.rgba = colours[k % colours.size()];
    line.label = std::to_string(k + 1) + " " + sequence[k];
    line.width = 0.008;
    for (const motion::RecordedFrame& f : moves[k].frames) {
      line.points.push_back({f.values[i], f.values[i + 1], s.table.height + 0.3});
    }
    line.points.push_back({moves[k].end[i], moves[k].end[i + 1], s.table.height + 0.3});
    d.lines.push_back(std::move(line));
  }
  d.caption = "plan overview: " + Joined(sequence, " -> ");
  // framed on what the plan concerns: the base, every object where it stood, the paths and
  // their ends, with room for the labels (not the whole table, which may surround the arm)
  std::array<double, 2> lo = s.robot_xy, hi = s.robot_xy;
  auto take = [&](double x, double y) {
    lo = {std::min(lo[0], x), std::min(lo[1], y)};
    hi = {std::max(hi[0], x), std::max(hi[1], y)};
  };
  for (const scene::ObjectSpec* o : s.Objects()) take(o->xy[0], o->xy[1]);
  for (const render::Decorations::Polyline& line : d.lines) {
    for (const auto& p : line.points) take(p[0], p[1]);
  }
  const double half = 0.5 * std::max(hi[0] - lo[0], hi[1] - lo[1]) + 0.15;
  const double fovy = w.model()->vis.global.fovy * M_PI / 180.0;
  const double distance = half / std::tan(0.5 * fovy);
  return render::OffscreenRenderer(w, size, size)
      .RenderFromAbove(w, {{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), s.table.height}, distance}, d);
}

// Draws a plan into args.out_dir (all or nothing): numbered frames, a keyframes sheet, a top
// view of where each object went (overview.png) and plan.json. The moves' frames come from the
// oracle's records when it simulated them (`oracle` may be null), else from simulating the
// plan again from the start; either way the objects must end where the plan says.
RenderResult RenderPlan(const scene::SceneSpec& scene, const taskplan::Sequence& sequence, const ordered_json& plan,
                        const RenderArgs& args, const PhysicsOracle* oracle, FramesAhead* ahead) {
  CheckRenderArgs(args);
  std::optional<Scratch> own;
  if (ahead == nullptr) own.emplace(args.out_dir);
  const Scratch& scratch = ahead != nullptr ? ahead->scratch() : *own;
  const Stopwatch clock;
  const scene::SceneSpec s = DrawingScene(scene, args.width, args.height);
  int simulated = 0;
  sim::World w(s);
  const FramePlan drawn(s, sequence, RecordsOf(s, sequence, args, oracle, &simulated), args.camera, args.width,
                        args.height, w);
  const std::vector<motion::MotionRecord>& moves = drawn.moves;
  for (size_t k = 0; k < moves.size(); ++k) {
    drawn.Pose(w, {k + 1, nullptr});
    CheckReplayMatches(plan, k, w, s, args.plan);
  }
  // the frames drawn ahead (the main job's), then the others
  const size_t ready = ahead != nullptr ? ahead->Complete(sequence) : 0;
  const std::vector<FramePlan::Job> jobs = drawn.Jobs();
  {
    FrameDrawer drawer(w, args);
    drawer.Draw(drawn, jobs, ready, jobs.size(), w, scratch);
    drawer.Finish();
  }
  const int frames = static_cast<int>(jobs.size());
  const render::Framing* framing = drawn.framing.get();
  const std::string& camera = args.camera;
  // keyframes: the start and the end of every step, at full size
  render::OffscreenRenderer renderer(w, args.width, args.height);
  std::vector<render::Image> keyframes;
  ordered_json steps = ordered_json::array();
  for (size_t k = 0; k <= moves.size(); ++k) {
    drawn.Pose(w, {k, nullptr});
    render::Decorations d = Highlights(s, k > 0 ? sequence[k - 1] : "");
    d.caption = k == 0 ? "start" : "after step " + std::to_string(k) + ": " + sequence[k - 1];
    keyframes.push_back(framing ? renderer.Render(w, framing->OfScene(w), d) : renderer.Render(w, camera, d));
    if (k > 0) {
      const motion::MotionRecord& m = moves[k - 1];
      steps.push_back({{"object", sequence[k - 1]}, {"feasible", true}, {"detail", "relocated"},
                       {"destination", m.destination}, {"control_steps", m.control_steps},
                       {"frames", m.frames.size()}});
    }
  }
  render::WritePng(render::ContactSheet(keyframes, std::min<int>(3, keyframes.size()), args.width >= 960 ? 2 : 1),
                   scratch.File("keyframes.png"), 1);
  render::WritePng(Overview(s, sequence, moves, w, kOverviewSize), scratch.File("overview.png"), 6);
  const ordered_json report = {{"scene", args.scene}, {"sequence", sequence}, {"steps", steps},
                               {"frames", frames}, {"fps", args.fps}, {"simulated_steps", simulated}};
  WriteText(scratch.File("plan.json"), report.dump(2) + "\n");
  scratch.MoveIntoPlace();
  if (!args.video.empty()) EncodeVideo(args.out_dir, args.fps, args.video);
  RenderResult r;
  r.out_dir = args.out_dir;
  r.frames = frames;
  r.simulated = simulated;
  r.drawn_ahead = static_cast<int>(ready);
  r.seconds = clock.Seconds();
  r.video = args.video;
  Tell(args.progress, args.quiet,
       Progress::Done("render", r.seconds,
                      Format("render: %d frames (%s%d moves simulated again) in %.1f s%s; keyframes.png, "
                             "overview.png, plan.json in %s",
                             frames, ready > 0 ? Format("%zu drawn while the plan was verified, ", ready).c_str() : "",
                             simulated, r.seconds,
                             ready > 0 ? " more" : Format(": %.1f frames/s", frames / std::max(1e-9, r.seconds)).c_str(),
                             args.out_dir.c_str())));
  return r;
}

// The oracle whose records a drawing uses: the cache's (options.cache), else none.
std::unique_ptr<PhysicsOracle> CachedOracle(const scene::SceneSpec& s, const RenderOptions& options) {
  if (options.cache.empty()) return nullptr;
  motion::RelocationOptions o;
  o.record_fps = options.fps;
  auto oracle = std::make_unique<PhysicsOracle>(s, o, 1);
  oracle->LoadCache(options.cache);
  return oracle;
}

RenderArgs ArgsOf(const Scene& scene, const std::string& plan, const std::string& out_dir, const RenderOptions& options) {
  RenderArgs args;
  static_cast<RenderOptions&>(args) = options;
  args.scene = scene.file();
  args.plan = plan;
  args.out_dir = out_dir;
  return args;
}

}  // namespace

RenderResult RenderWithOracle(const Scene& scene, const std::string& plan_path, const std::string& out_dir,
                              const RenderOptions& options, const PhysicsOracle* oracle) {
  // every input is checked before any work
  ordered_json plan;
  const taskplan::Sequence sequence = ReadPlanFile(plan_path, scene.spec(), scene.file(), &plan);
  const RenderArgs args = ArgsOf(scene, plan_path, out_dir, options);
  CheckRenderArgs(args);
  return RenderPlan(scene.spec(), sequence, plan, args, oracle, nullptr);
}

RenderResult Render(const Scene& scene, const std::string& plan_path, const std::string& out_dir,
                    const RenderOptions& options) {
  const std::unique_ptr<PhysicsOracle> cached = CachedOracle(scene.spec(), options);
  return RenderWithOracle(scene, plan_path, out_dir, options, cached.get());
}

RenderResult RenderSteps(const Scene& scene, const taskplan::Sequence& sequence, const std::vector<PlanStep>& steps,
                         const std::string& label, const std::string& out_dir, const RenderOptions& options,
                         const PhysicsOracle* oracle, FramesAhead* ahead) {
  const RenderArgs args = ArgsOf(scene, label, out_dir, options);
  CheckRenderArgs(args);
  return RenderPlan(scene.spec(), sequence, {{"steps", StepsJson(steps)}}, args, oracle, ahead);
}

RenderResult Render(const Scene& scene, const PlanResult& plan, const std::string& out_dir,
                    const RenderOptions& options) {
  if (!plan.scene.empty() && plan.scene != scene.file()) {
    throw InputError("render: the plan was made on " + plan.scene + ", not on " + scene.file());
  }
  if (!plan.found) throw InputError("render: the plan reaches no target; there is nothing to draw");
  for (const std::string& name : plan.sequence) {
    const scene::ObjectSpec* o = scene.spec().Find(name);
    if (o == nullptr || o->is_fixture) throw InputError("render: the plan names '" + name + "', not an object of " + scene.file());
  }
  CheckRenderArgs(ArgsOf(scene, "the plan of " + plan.source, out_dir, options));
  const std::unique_ptr<PhysicsOracle> cached = CachedOracle(scene.spec(), options);
  return RenderSteps(scene, plan.sequence, plan.steps, "the plan of " + plan.source, out_dir, options, cached.get());
}


}  // namespace qtree::api
