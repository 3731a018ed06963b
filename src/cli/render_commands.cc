// The render commands.
#include "cli/render_commands.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/cli_util.h"
#include "cli/plan_commands.h"
#include "cli/plan_file.h"
#include "cli/scene_commands.h"
#include "common/error.h"
#include "common/format.h"
#include "oracle/physics_oracle.h"
#include "render/renderer.h"
#include "scene/mjcf_composer.h"
#include "scene/scene_loader.h"
#include "sim/world.h"

namespace qtree::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using oracle::PhysicsOracle;

// Refuses bad options before any work.
void CheckRenderArgs(const RenderArgs& args) {
  if (args.fps < 1 || args.fps > 120) throw InputError("--fps: expected 1 to 120");
  if (args.width < 16 || args.height < 16 || args.width > 4096 || args.height > 4096) {
    throw InputError("--width/--height: expected 16 to 4096 pixels");
  }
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

// Refuses a replay whose object positions after step k are not where planning put them.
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

}  // namespace

int RenderPlan(const RenderArgs& args) {
  // every input is checked before any work
  scene::SceneSpec s = scene::LoadScene(args.scene);
  ordered_json plan;
  const taskplan::Sequence sequence = ReadPlanFile(args.plan, s, args.scene, &plan);
  CheckRenderArgs(args);
  const Scratch scratch(args.out_dir);

  s.render_width = std::max(s.render_width, args.width);
  s.render_height = std::max(s.render_height, args.height);
  sim::World world(s);
  render::OffscreenRenderer renderer(world, args.width, args.height);
  const std::string camera = !args.camera.empty() ? args.camera : (s.cameras.empty() ? "" : s.cameras.front().name);
  int frame = 0;
  double next_time = 0.0;
  auto shoot = [&](const sim::World& w) {
    render::WritePng(renderer.Render(w, camera), scratch.File(Format("frame_%05d.png", frame++)));
  };
  world.set_step_observer([&](const sim::World& w) {
    if (w.data()->time + 1e-9 >= next_time) {
      shoot(w);
      next_time += 1.0 / args.fps;
    }
  });
  std::vector<render::Image> keyframes = {renderer.Render(world, camera)};
  shoot(world);
  const motion::Relocator relocator(s, RelocationOptionsOf(false));
  ordered_json steps = ordered_json::array();
  for (size_t k = 0; k < sequence.size(); ++k) {
    const std::string& object = sequence[k];
    const motion::Relocation r = relocator.Relocate(world, object, motion::FreeDestinations(world, s, object));
    if (!r.feasible) {
      throw InputError({InputProblem{args.plan, 0, 0, "the plan is infeasible in " + args.scene + ": step " +
                                                          std::to_string(k + 1) + " (" + object + ") " +
                                                          motion::StatusName(r.status) + ": " + r.detail}});
    }
    CheckReplayMatches(plan, k, world, s, args.plan);
    keyframes.push_back(renderer.Render(world, camera));
    steps.push_back({{"object", object}, {"feasible", true}, {"detail", r.detail},
                     {"destination", r.destination}, {"control_steps", r.trajectory.size()}});
    std::fprintf(stderr, "render: step %zu/%zu %s relocated, %d frames\n", k + 1, sequence.size(),
                 object.c_str(), frame);
  }
  world.set_step_observer(nullptr);
  render::WritePng(render::ContactSheet(keyframes, std::min<int>(4, keyframes.size()), 2),
                   scratch.File("keyframes.png"));
  const ordered_json report = {{"scene", args.scene}, {"sequence", sequence}, {"steps", steps},
                               {"frames", frame}, {"fps", args.fps}};
  WriteText(scratch.File("plan.json"), report.dump(2) + "\n");
  scratch.MoveIntoPlace();
  if (!args.video.empty()) EncodeVideo(args.out_dir, args.fps, args.video);
  std::fprintf(stderr, "render: %d frames, keyframes.png and plan.json in %s\n", frame, args.out_dir.c_str());
  return static_cast<int>(ExitCode::kOk);
}

int MainJob(const std::string& path) {
  const int checked = SceneCheck(path, false);
  if (checked != 0) return checked;
  std::printf("\nplanning with the blocker-guided search on the physics oracle\n");
  const scene::SceneSpec s = scene::LoadScene(path);
  PhysicsOracle oracle(s, RelocationOptionsOf(false), 2);
  const Stopwatch clock;
  const taskplan::SearchResult r = Certified(&oracle, false, true);
  const std::string seq = Joined(r.sequence, " -> ");
  std::printf("sequence: %s\noracle calls %d in %d rounds, %.1f s; optimum %s\n", seq.empty() ? "(none)" : seq.c_str(),
              r.oracle_calls, r.rounds, clock.Seconds(),
              !r.found ? "not found"
              : r.certificate.proven ? ("proven (" + r.certificate.method + (r.certificate.assumptions.empty() ? "" : ", assuming ") +
                                        Joined(r.certificate.assumptions, " and ") + ")").c_str()
                                     : "not proven");
  for (const std::string& v : r.certificate.violations) std::printf("  assumption broken: %s\n", v.c_str());
  if (!r.found) {
    const taskplan::Answer t = oracle.Ask({}, s.target.name);
    std::printf("the target from the start: %s", t.reason.c_str());
    for (const auto& set : t.blockers) std::printf("; blocked until %s", Joined(set, " + ").c_str());
    std::printf("\n");
    return static_cast<int>(ExitCode::kNoSolution);
  }
  // render the plan (frames, keyframes, plan.json) by replaying it in physics
  const fs::path dir = fs::path(scene::DataDir()) / "renders" / s.name;
  fs::create_directories(dir);
  ordered_json plan_json;
  plan_json["sequence"] = r.sequence;
  plan_json["certificate"] = CertificateJson(r.certificate);
  plan_json["steps"] = StepsOf(&oracle, r.sequence);
  const std::string plan_path = (dir / "plan_trained.json").string();
  WriteText(plan_path, plan_json.dump(2) + "\n");
  RenderArgs ra;
  ra.scene = path;
  ra.plan = plan_path;
  ra.out_dir = dir.string();
  ra.fps = 10;
  ra.width = 480;
  ra.height = 360;
  RenderPlan(ra);
  std::printf("rendered: %s (frames, keyframes.png, plan.json)\n", dir.string().c_str());
  return static_cast<int>(ExitCode::kOk);
}


void AddRenderCommands(CLI::App& app, int* code) {
  auto ra = std::make_shared<RenderArgs>();
  CLI::App* render = app.add_subcommand("render", "replay a plan in physics and render PNG frames");
  render->add_option("SCENE", ra->scene, "scene YAML file")->required();
  render->add_option("--plan", ra->plan, "plan JSON (qtree plan --out)")->required();
  render->add_option("-o,--out", ra->out_dir, "output folder")->required();
  render->add_option("--fps", ra->fps, "frames per simulated second (default 30)");
  render->add_option("--width", ra->width, "pixels (default 640)");
  render->add_option("--height", ra->height, "pixels (default 480)");
  render->add_option("--camera", ra->camera, "camera name (default: the scene's first)");
  render->add_option("--video", ra->video, "also encode an MP4 with ffmpeg");
  render->callback([ra, code] { *code = RenderPlan(*ra); });
  auto scene = std::make_shared<std::string>();
  CLI::App* run = app.add_subcommand("run", "the main job: check, plan with physics, render");
  run->add_option("SCENE", *scene, "scene YAML file")->required();
  run->callback([scene, code] { *code = MainJob(*scene); });
}

}  // namespace qtree::cli
