// Drawing plans: frames, keyframes, the overview, a video.
#include "api/render.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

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

// A scratch folder beside the output folder: everything is written there first and moved into
// place only when all of it succeeded; removed in any case.
class Scratch {
 public:
  explicit Scratch(const std::string& out_dir) : out_(out_dir) {
    const fs::path parent = out_.has_parent_path() ? out_.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(parent, ec)) {
      throw InputError({InputProblem{out_dir, 0, 0, "the output folder's parent does not exist"}});
    }
    dir_ = parent / (".qtree-render-" + std::to_string(::getpid()));
    fs::remove_all(dir_, ec);
    if (!fs::create_directories(dir_, ec) || ec) {
      throw InputError({InputProblem{out_dir, 0, 0, "cannot write in the output folder"}});
    }
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  std::string File(const std::string& name) const { return (dir_ / name).string(); }

  // Old frames out of the output folder, the new files in.
  void MoveIntoPlace() const {
    std::error_code ec;
    fs::create_directories(out_, ec);
    if (ec) throw InputError({InputProblem{out_.string(), 0, 0, "cannot create the output folder"}});
    for (const auto& entry : fs::directory_iterator(out_)) {
      if (entry.path().filename().string().rfind("frame_", 0) == 0) fs::remove(entry.path(), ec);
    }
    for (const auto& entry : fs::directory_iterator(dir_)) {
      fs::rename(entry.path(), out_ / entry.path().filename(), ec);
      if (ec) throw InputError({InputProblem{out_.string(), 0, 0, "cannot write in the output folder"}});
    }
  }

 private:
  fs::path out_, dir_;
};

// Refuses a replay whose object positions after step k (the drawing world's state) are not
// where planning put them.
void CheckReplayMatches(const ordered_json& plan, size_t k, const sim::World& world, const scene::SceneSpec& s,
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

using oracle::StatesBefore;

// One frame to draw: the step it belongs to (sequence.size() for none) and its recorded state.
struct FrameJob {
  size_t step = 0;
  const motion::RecordedFrame* frame = nullptr;  // nullptr: the state before `step`
};

// Puts a drawing world in a frame's state.
void Pose(sim::World& w, const std::vector<std::vector<float>>& before, const std::vector<motion::MotionRecord>& moves,
          const FrameJob& job) {
  std::vector<int> all(before[job.step].size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  w.SetPositions(all, before[job.step]);
  if (job.frame != nullptr) w.SetPositions(moves[job.step].qpos_index, job.frame->values);
}

// The moved object in orange, labelled; the target in green, labelled.
render::Decorations Highlights(const scene::SceneSpec& s, const std::string& moving) {
  render::Decorations d;
  if (!moving.empty() && moving != s.target.name) d.highlights.push_back({moving, {1.0f, 0.55f, 0.1f, 1}, 0.35f, moving});
  d.highlights.push_back({s.target.name, {0.2f, 0.85f, 0.3f, 1}, 0.3f, s.target.name});
  return d;
}

}  // namespace

std::string RenderCaption(size_t step, size_t steps, const std::string& object, const std::string& phase) {
  if (step >= steps) return steps == 0 ? "the scene" : "plan done: " + std::to_string(steps) + " moves";
  return "step " + std::to_string(step + 1) + " of " + std::to_string(steps) + ": " + object + "\n" + phase;
}

namespace {

// One frame from the named camera, or (framing given) from the view that follows the plan: the
// scene's at the start and the end (*start keeps the first), the move's eased view otherwise.
render::Image DrawFrame(render::OffscreenRenderer& renderer, const sim::World& w, const std::string& camera,
                        const render::Framing* framing, const std::vector<motion::MotionRecord>& moves,
                        const FrameJob& job, bool first, render::FreeView* start, const render::Decorations& d) {
  if (framing == nullptr) return renderer.Render(w, camera, d);
  if (job.frame == nullptr) {
    const render::FreeView v = framing->OfScene(w);
    if (first) *start = v;
    return renderer.Render(w, v, d);
  }
  const std::vector<motion::RecordedFrame>& fr = moves[job.step].frames;
  const size_t index = static_cast<size_t>(job.frame - fr.data());
  return renderer.Render(w, framing->OfMoveFrame(job.step, index, fr.size(), *start), d);
}

// Draws the frames on one OSMesa context (llvmpipe spreads each frame over the cores itself;
// two contexts drawing at once crash Mesa's OSMesa) while `threads` - 1 others encode them
// (at least one).
void DrawFrames(const scene::SceneSpec& s, const taskplan::Sequence& sequence,
                const std::vector<motion::MotionRecord>& moves, const std::vector<std::vector<float>>& before,
                const RenderArgs& args, const std::string& camera, const render::Framing* framing, const Scratch& scratch,
                int* frames) {
  std::vector<FrameJob> jobs = {{0, nullptr}};
  for (size_t k = 0; k < moves.size(); ++k) {
    for (const motion::RecordedFrame& f : moves[k].frames) jobs.push_back({k, &f});
  }
  jobs.push_back({moves.size(), nullptr});
  *frames = static_cast<int>(jobs.size());
  // the drawn frames wait for an encoder (a few at most: memory stays bounded)
  render::PngPool encoders(std::max(1, args.threads - 1), 8, 1);
  sim::World w(s);
  render::OffscreenRenderer renderer(w, args.width, args.height);
  // shadows cost half a frame, the floor's reflection draws the scene again: the keyframes
  // have both
  renderer.set_shadows(false);
  renderer.set_reflections(false);
  render::FreeView start;
  for (size_t i = 0; i < jobs.size(); ++i) {
    ThrowIfInterrupted();
    Pose(w, before, moves, jobs[i]);
    const size_t k = jobs[i].step;
    render::Decorations d = Highlights(s, k < sequence.size() ? sequence[k] : "");
    d.caption = RenderCaption(k, sequence.size(), k < sequence.size() ? sequence[k] : "",
                              jobs[i].frame != nullptr ? motion::PhaseName(jobs[i].frame->phase) : "start");
    render::Image image = DrawFrame(renderer, w, camera, framing, moves, jobs[i], i == 0, &start, d);
    if (!encoders.Write(std::move(image), scratch.File(Format("frame_%05zu.png", i)))) break;
  }
  encoders.Finish();
}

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
RenderResult RenderPlan(scene::SceneSpec s, const taskplan::Sequence& sequence, const ordered_json& plan,
                        const RenderArgs& args, const PhysicsOracle* oracle) {
  CheckRenderArgs(args);
  const Scratch scratch(args.out_dir);
  const Stopwatch clock;
  constexpr int kOverview = 720;
  s.render_width = std::max({s.render_width, args.width, kOverview});
  s.render_height = std::max({s.render_height, args.height, kOverview});
  int simulated = 0;
  const std::vector<motion::MotionRecord> moves = RecordsOf(s, sequence, args, oracle, &simulated);
  sim::World w(s);
  const std::vector<std::vector<float>> before = StatesBefore(w, moves);
  for (size_t k = 0; k < moves.size(); ++k) {
    Pose(w, before, moves, {k + 1, nullptr});
    CheckReplayMatches(plan, k, w, s, args.plan);
  }
  // a camera named on the command line stays where it is; else the view follows each move
  const std::string camera = args.camera;
  std::unique_ptr<render::Framing> framing;
  if (camera.empty()) {
    framing = std::make_unique<render::Framing>(render::FrameMoves(s, w, moves, sequence, args.width, args.height,
                                                   [&](size_t k, const motion::RecordedFrame* f) {
                                                     Pose(w, before, moves, {k, f});
                                                   }));
  }
  int frames = 0;
  DrawFrames(s, sequence, moves, before, args, camera, framing.get(), scratch, &frames);
  // keyframes: the start and the end of every step, at full size
  render::OffscreenRenderer renderer(w, args.width, args.height);
  std::vector<render::Image> keyframes;
  ordered_json steps = ordered_json::array();
  for (size_t k = 0; k <= moves.size(); ++k) {
    Pose(w, before, moves, {k, nullptr});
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
  render::WritePng(Overview(s, sequence, moves, w, kOverview), scratch.File("overview.png"), 6);
  const ordered_json report = {{"scene", args.scene}, {"sequence", sequence}, {"steps", steps},
                               {"frames", frames}, {"fps", args.fps}, {"simulated_steps", simulated}};
  WriteText(scratch.File("plan.json"), report.dump(2) + "\n");
  scratch.MoveIntoPlace();
  if (!args.video.empty()) EncodeVideo(args.out_dir, args.fps, args.video);
  RenderResult r;
  r.out_dir = args.out_dir;
  r.frames = frames;
  r.simulated = simulated;
  r.seconds = clock.Seconds();
  r.video = args.video;
  Tell(args.progress, args.quiet,
       Progress::Done("render", r.seconds,
                      Format("render: %d frames (%d moves simulated again) in %.1f s: %.1f frames/s; keyframes.png, "
                             "overview.png, plan.json in %s",
                             frames, simulated, r.seconds, frames / std::max(1e-9, r.seconds), args.out_dir.c_str())));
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
  return RenderPlan(scene.spec(), sequence, plan, args, oracle);
}

RenderResult Render(const Scene& scene, const std::string& plan_path, const std::string& out_dir,
                    const RenderOptions& options) {
  const std::unique_ptr<PhysicsOracle> cached = CachedOracle(scene.spec(), options);
  return RenderWithOracle(scene, plan_path, out_dir, options, cached.get());
}

RenderResult RenderSteps(const Scene& scene, const taskplan::Sequence& sequence, const std::vector<PlanStep>& steps,
                         const std::string& label, const std::string& out_dir, const RenderOptions& options,
                         const PhysicsOracle* oracle) {
  const RenderArgs args = ArgsOf(scene, label, out_dir, options);
  CheckRenderArgs(args);
  return RenderPlan(scene.spec(), sequence, {{"steps", StepsJson(steps)}}, args, oracle);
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
