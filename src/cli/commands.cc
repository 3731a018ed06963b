// The qtree command line.
#include "cli/commands.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

#include "common/error.h"
#include "scene/mjcf_composer.h"
#include "scene/scene_generator.h"
#include "scene/scene_loader.h"
#include "render/renderer.h"
#include "cli/physics_oracle.h"
#include "cli/plot.h"
#include "sim/settle.h"
#include "sim/world.h"
#include "taskplan/bench.h"
#include "taskplan/exact_solver.h"
#include "taskplan/qtree.h"
#include "taskplan/synthetic_oracle.h"

namespace qtree::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

constexpr double kRadToDeg = 180.0 / M_PI;

// Settles the scene and prints its summary; returns the exit code.
int SceneCheck(const std::string& path, bool json) {
  const scene::SceneSpec s = scene::LoadScene(path);
  sim::World world(s);
  const sim::SettleReport report = sim::Settle(world, s, 1.0);
  if (json) {
    ordered_json j;
    j["scene"] = s.name;
    j["file"] = path;
    j["settle_seconds"] = report.seconds;
    j["bodies"] = world.model()->nbody;
    j["dofs"] = world.model()->nv;
    for (const sim::RestingObject& o : report.objects) {
      j["objects"].push_back({{"name", o.name},
                              {"target", o.name == s.target.name},
                              {"distance_from_base", o.distance_from_base},
                              {"moved", o.moved},
                              {"tilt_deg", o.tilt * kRadToDeg},
                              {"touching", o.touching}});
    }
    j["arm_contacts"] = report.arm_contacts.size();
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("scene %s (%s): %zu obstacles, target '%s', %d bodies, %d dofs\n", s.name.c_str(),
                path.c_str(), s.obstacles.size(), s.target.name.c_str(), world.model()->nbody,
                world.model()->nv);
    std::printf("settled %.1f s with the arm holding home\n", report.seconds);
    std::printf("  %-10s %-8s %10s %10s %9s  %s\n", "object", "shape", "base [m]", "moved [mm]",
                "tilt [deg]", "resting on");
    for (size_t i = 0; i < report.objects.size(); ++i) {
      const sim::RestingObject& o = report.objects[i];
      std::string touching;
      for (const std::string& t : o.touching) touching += (touching.empty() ? "" : ", ") + (t == "world" ? std::string("table") : t);
      std::printf("  %-10s %-8s %10.3f %10.2f %9.2f  %s\n", o.name.c_str(),
                  scene::ShapeName(s.Objects()[i]->shape), o.distance_from_base, o.moved * 1e3,
                  o.tilt * kRadToDeg, touching.c_str());
    }
    std::printf("arm contacts with objects or table: %zu\n", report.arm_contacts.size());
  }
  return static_cast<int>(ExitCode::kOk);
}

int SceneMjcf(const std::string& path, const std::string& out) {
  const scene::SceneSpec s = scene::LoadScene(path);
  const scene::ComposedModel model = scene::ComposeMjcf(s);
  sim::World check(model);  // refuse to write a model MuJoCo would not load
  scene::WriteComposedModel(model, out);
  std::fprintf(stderr, "wrote %s (%zu mesh files)\n", out.c_str(), model.files.size());
  return static_cast<int>(ExitCode::kOk);
}

// The names joined by a separator ("O3 -> O5", "O1 + O2").
std::string Joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

// Writes a PNG atomically (a temporary file renamed into place).
void WritePngInPlace(const render::Image& image, const std::string& path) {
  const std::string tmp = path + ".tmp.png";
  render::WritePng(image, tmp);
  fs::rename(tmp, path);
}

// Writes a text file atomically (a temporary file renamed into place); InputError otherwise.
void WriteText(const std::string& path, const std::string& text) {
  const fs::path p(path);
  if (p.has_parent_path() && !fs::is_directory(p.parent_path())) {
    throw InputError({InputProblem{path, 0, 0, "output folder does not exist"}});
  }
  const std::string tmp = path + ".tmp";
  std::ofstream f(tmp);
  f << text;
  f.close();
  if (!f) {
    fs::remove(tmp);
    throw InputError({InputProblem{path, 0, 0, "cannot write file"}});
  }
  fs::rename(tmp, path);
}

int SceneRender(const std::string& path, const std::string& out, const std::string& camera,
                int width, int height, double settle) {
  scene::SceneSpec s = scene::LoadScene(path);
  if (width < 16 || height < 16 || width > 4096 || height > 4096) {
    throw InputError("--width/--height: expected 16 to 4096 pixels");
  }
  if (!(settle >= 0.0 && settle <= 10.0)) throw InputError("--settle: expected 0 to 10 s");
  s.render_width = std::max(s.render_width, width);
  s.render_height = std::max(s.render_height, height);
  sim::World world(s);
  if (settle > 0.0) world.Step(static_cast<int>(settle / world.model()->opt.timestep));
  render::OffscreenRenderer renderer(world, width, height);
  WritePngInPlace(renderer.Render(world, camera), out);
  std::fprintf(stderr, "wrote %s (%dx%d, camera %s)\n", out.c_str(), width, height,
               camera.empty() ? "default" : camera.c_str());
  return static_cast<int>(ExitCode::kOk);
}

int SceneGenerate(int obstacles, uint64_t seed, const std::string& out) {
  const scene::SceneSpec s = scene::GenerateScene(obstacles, seed);
  const std::string text = scene::SceneToYaml(
      s, "generated by: qtree scene generate --obstacles " + std::to_string(obstacles) +
             " --seed " + std::to_string(seed));
  if (out.empty() || out == "-") {
    std::cout << text;
  } else {
    WriteText(out, text);
    std::fprintf(stderr, "wrote %s (%d obstacles, seed %llu)\n", out.c_str(), obstacles,
                 static_cast<unsigned long long>(seed));
  }
  return static_cast<int>(ExitCode::kOk);
}

// Options shared by plan and bench.
struct PlanArgs {
  std::string scene;
  std::string synthetic;
  std::string policy = "heg";
  uint64_t seed = 1;
  int max_episodes = 5000;
  double beta = 1e-3;
  int steady_episodes = 100;
  bool json = false;
  std::string out;
  std::string cache;
  bool quiet = false;
  bool no_physics = false;
};

// Forwards to another oracle (shared by the trainings of a bench on one physics scene).
class ForwardingOracle : public taskplan::FeasibilityOracle {
 public:
  explicit ForwardingOracle(taskplan::FeasibilityOracle* inner) : inner_(inner) {}
  std::vector<std::string> Obstacles() const override { return inner_->Obstacles(); }
  std::string Target() const override { return inner_->Target(); }
  std::string ContentHash() const override { return inner_->ContentHash(); }

 protected:
  taskplan::Answer DoAsk(const taskplan::Sequence& s, const std::string& o) override {
    return inner_->Ask(s, o);
  }

 private:
  taskplan::FeasibilityOracle* inner_;
};

motion::RelocationOptions RelocationOptionsOf(bool no_physics) {
  motion::RelocationOptions o;
  o.physics = !no_physics;
  return o;
}

// The oracle of a plan: synthetic, or the motion layer on a scene.
std::unique_ptr<taskplan::FeasibilityOracle> MakeOracle(const PlanArgs& a) {
  if (!a.synthetic.empty()) {
    return std::make_unique<taskplan::SyntheticOracle>(taskplan::SyntheticOracle::FromFile(a.synthetic));
  }
  if (a.scene.empty()) throw InputError("give a SCENE or --synthetic FILE");
  return std::make_unique<PhysicsOracle>(scene::LoadScene(a.scene), RelocationOptionsOf(a.no_physics));
}

taskplan::QTreeOptions OptionsOf(const PlanArgs& a) {
  taskplan::QTreeOptions o;
  o.policy = taskplan::ParsePolicy(a.policy);
  o.seed = a.seed;
  o.max_episodes = a.max_episodes;
  o.beta = a.beta;
  o.steady_episodes = a.steady_episodes;
  o.Validate();
  return o;
}

// One progress line of a training on stderr.
void PrintProgress(const taskplan::Progress& p, double seconds) {
  std::fprintf(stderr, "  episode %5d  oracle calls %5d  eps %.4f  Qbar %10.3f  %.2f s\n", p.episode,
               p.oracle_calls, p.epsilon, p.qbar, seconds);
}

// The exhaustive search's default bound on feasible sequences (in effect none).
constexpr int64_t kUnbounded = 10000000;

// Exhaustive search; with `show`, a progress line on stderr at most every second and one at the
// end.
taskplan::ScenarioAnalysis Exhaustive(taskplan::FeasibilityOracle* oracle, int64_t limit, bool show) {
  if (!show) return taskplan::AnalyzeExhaustive(oracle, limit);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  double printed = -1.0;
  const taskplan::ScenarioAnalysis x =
      taskplan::AnalyzeExhaustive(oracle, limit, [&](const taskplan::AnalysisProgress& p) {
        const double t = elapsed();
        if (t - printed < 1.0) return;  // at most a line a second
        printed = t;
        std::fprintf(stderr, "  analyze: oracle calls %5d  prefixes %6lld  feasible sequences %6lld  best level %d  %.1f s\n",
                     p.oracle_calls, static_cast<long long>(p.prefixes), static_cast<long long>(p.feasible_count),
                     p.best_level, t);
      });
  std::fprintf(stderr, "  analyze: done, %d oracle calls, %.1f s\n", x.oracle_calls, elapsed());
  return x;
}

// Where every object stands after each step of a plan (for replays to compare against).
ordered_json StepsOf(PhysicsOracle* oracle, const taskplan::Sequence& sequence) {
  ordered_json steps = ordered_json::array();
  for (size_t k = 1; k <= sequence.size(); ++k) {
    std::string why;
    if (!oracle->ShowStateAfter(taskplan::Sequence(sequence.begin(), sequence.begin() + k), &why)) {
      throw std::runtime_error("the planned sequence does not replay: " + why);
    }
    ordered_json positions;
    for (const auto& [name, p] : motion::ObjectPositions(oracle->world(), oracle->scene())) {
      positions[name] = {std::round(p[0] * 1e6) / 1e6, std::round(p[1] * 1e6) / 1e6,
                         std::round(p[2] * 1e6) / 1e6};
    }
    steps.push_back({{"object", sequence[k - 1]}, {"positions", positions}});
  }
  return steps;
}

int Plan(const PlanArgs& a) {
  const taskplan::QTreeOptions options = OptionsOf(a);
  std::unique_ptr<taskplan::FeasibilityOracle> oracle = MakeOracle(a);
  if (!a.cache.empty()) oracle->LoadCache(a.cache);
  std::fprintf(stderr, "plan: policy %s, seed %llu, Ep_max %d, beta %g\n", a.policy.c_str(),
               static_cast<unsigned long long>(a.seed), options.max_episodes, options.beta);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  taskplan::QTree tree(oracle.get(), options);
  const taskplan::TrainingResult r = tree.Train([&](const taskplan::Progress& p) {
    if (!a.quiet) PrintProgress(p, elapsed());
  });
  const double train_seconds = elapsed();
  // the optimum by exhaustive search, for 1st* and the optimality flag; on the same oracle,
  // after training, so that the training's call count stays its own and physics answers are
  // reused
  // on a physics scene the search is bounded (each answer costs a relocation): a truncated
  // search cannot judge optimality
  const bool is_scene = a.synthetic.empty();
  const taskplan::ScenarioAnalysis exact = Exhaustive(oracle.get(), is_scene ? 200 : kUnbounded, is_scene && !a.quiet);
  if (!a.cache.empty()) oracle->SaveCache(a.cache);
  ordered_json j;
  j["source"] = a.synthetic.empty() ? a.scene : a.synthetic;
  j["policy"] = a.policy;
  j["seed"] = a.seed;
  j["sequence"] = r.sequence;
  j["found"] = r.found;
  if (exact.truncated) {
    j["optimal"] = nullptr;  // unknown: the exhaustive search stopped at its bound
  } else {
    j["optimal"] = r.found && r.sequence.size() == exact.optimal.size();
  }
  j["episodes"] = r.episodes;
  j["oracle_calls"] = r.oracle_calls;
  j["first_optimal_episode"] = r.FirstOptimalEpisode(exact.optimal_level);
  j["converged"] = r.converged;
  j["tree_nodes"] = r.tree_nodes;
  j["final_epsilon"] = r.final_epsilon;
  j["qbar_final"] = r.qbar.empty() ? 0.0 : r.qbar.back();
  j["exhaustive"] = {{"optimal", exact.optimal},
                     {"optimal_level", exact.optimal_level},
                     {"feasible_sequences", exact.feasible_count},
                     {"truncated", exact.truncated},
                     {"xi_t", exact.total_sequences}};
  if (auto* physics = dynamic_cast<PhysicsOracle*>(oracle.get()); physics != nullptr && r.found) {
    j["scene"] = a.scene;
    j["steps"] = StepsOf(physics, r.sequence);
  }
  j["timing"] = {{"train_seconds", train_seconds}};
  if (!a.out.empty()) WriteText(a.out, j.dump(2) + "\n");
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    const std::string seq = Joined(r.sequence, " -> ");
    const char* verdict = !r.found                ? "  (target not reached)"
                          : j["optimal"].is_null() ? "  (optimality unknown)"
                          : j["optimal"].get<bool>() ? "  (optimal)"
                                                     : "  (not optimal)";
    std::printf("sequence: %s%s\n", seq.empty() ? "(none)" : seq.c_str(), verdict);
    std::printf("episodes %d, oracle calls %d, 1st* %d, %s, tree nodes %d, %.3f s\n", r.episodes,
                r.oracle_calls, j["first_optimal_episode"].get<int>(),
                r.converged ? "steady state" : "stopped at Ep_max", r.tree_nodes, train_seconds);
  }
  return static_cast<int>(r.found ? ExitCode::kOk : ExitCode::kNoSolution);
}

int Analyze(const PlanArgs& a) {
  std::unique_ptr<taskplan::FeasibilityOracle> oracle = MakeOracle(a);
  if (!a.cache.empty()) oracle->LoadCache(a.cache);
  const taskplan::ScenarioAnalysis x = Exhaustive(oracle.get(), kUnbounded, true);
  ordered_json j;
  if (!a.cache.empty()) oracle->SaveCache(a.cache);
  j["source"] = a.synthetic.empty() ? a.scene : a.synthetic;
  j["obstacles"] = oracle->Obstacles().size();
  j["solvable"] = x.solvable;
  j["optimal"] = x.optimal;
  j["optimal_level"] = x.optimal_level;
  j["optimal_sequences"] = x.optimal_count;
  j["feasible_sequences"] = x.feasible_count;
  j["xi_t"] = x.total_sequences;
  j["xi_opt_over_xi_t"] = x.OptimalRatio();
  j["xi_over_xi_t"] = x.FeasibleRatio();
  j["oracle_calls"] = x.oracle_calls;
  j["truncated"] = x.truncated;
  if (const auto* physics = dynamic_cast<const PhysicsOracle*>(oracle.get())) {
    // wall time per motion-layer call by how it ended (stderr: timings are not part of the
    // deterministic answer)
    std::map<std::string, std::vector<double>> by_outcome;
    for (const PhysicsOracle::CallRecord& c : physics->calls()) by_outcome[c.outcome].push_back(c.seconds);
    for (auto& [outcome, t] : by_outcome) {
      std::sort(t.begin(), t.end());
      const size_t m = t.size() / 2;
      const double median = t.size() % 2 == 1 ? t[m] : 0.5 * (t[m - 1] + t[m]);
      std::fprintf(stderr, "  calls %-20s %4zu  median %7.3f s  max %7.3f s\n", outcome.c_str(), t.size(),
                   median, t.back());
    }
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    const std::string seq = Joined(x.optimal, " -> ");
    std::printf("optimum: %s (level %d, %lld such)\n", seq.c_str(), x.optimal_level,
                static_cast<long long>(x.optimal_count));
    std::printf("feasible sequences xi = %lld of xi_t = %.6g; xi*/xi_t = %.3g%%, xi/xi_t = %.3g%%\n",
                static_cast<long long>(x.feasible_count), x.total_sequences,
                100.0 * x.OptimalRatio(), 100.0 * x.FeasibleRatio());
  }
  return static_cast<int>(x.solvable ? ExitCode::kOk : ExitCode::kNoSolution);
}

int Bench(const PlanArgs& a, int runs, const std::vector<std::string>& policy_names,
          const std::string& csv, const std::string& plot, int threads_wanted) {
  int threads = threads_wanted;
  if (runs < 1) throw InputError("--runs: expected at least 1");
  if (!plot.empty()) {
    const fs::path p(plot);
    if (p.has_parent_path() && !fs::is_directory(p.parent_path())) {
      throw InputError({InputProblem{plot, 0, 0, "output folder does not exist"}});
    }
  }
  const taskplan::QTreeOptions options = OptionsOf(a);
  std::vector<taskplan::Policy> policies;
  for (const std::string& p : policy_names) policies.push_back(taskplan::ParsePolicy(p));
  std::unique_ptr<taskplan::FeasibilityOracle> proto = MakeOracle(a);
  auto* synthetic = dynamic_cast<taskplan::SyntheticOracle*>(proto.get());
  const taskplan::ScenarioAnalysis exact = Exhaustive(proto.get(), kUnbounded, synthetic == nullptr);
  if (synthetic == nullptr) threads = 1;  // one physics world, answers shared by every training
  std::fprintf(stderr, "bench: %d runs per policy, seeds 1..%d, optimum level %d\n", runs, runs,
               exact.optimal_level);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<taskplan::BenchRun> result = taskplan::RunBench(
      [&]() -> std::unique_ptr<taskplan::FeasibilityOracle> {
        if (synthetic != nullptr) return std::make_unique<taskplan::SyntheticOracle>(*synthetic);
        return std::make_unique<ForwardingOracle>(proto.get());
      },
      policies, runs,
      options, exact.optimal, threads);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<taskplan::PolicySummary> summary = taskplan::Summarize(result);
  std::cout << taskplan::FormatTable(summary);
  if (!plot.empty()) {
    // Fig. 4 (first time the optimum is reached) and Fig. 5 (episodes to steady state)
    Panel first{"1st* episode", {}}, converge{"episodes", {}}, calls{"mp calls", {}};
    for (const taskplan::PolicySummary& ps : summary) {
      first.bars.push_back({taskplan::PolicyName(ps.policy), ps.first_optimal.mean, ps.first_optimal.std});
      converge.bars.push_back({taskplan::PolicyName(ps.policy), ps.episodes.mean, ps.episodes.std});
      calls.bars.push_back({taskplan::PolicyName(ps.policy), ps.oracle_calls.mean, ps.oracle_calls.std});
    }
    WritePngInPlace(BarChart({first, converge, calls}), plot);
    std::fprintf(stderr, "bench: wrote %s\n", plot.c_str());
  }
  std::fprintf(stderr, "bench: %zu trainings in %.3f s\n", result.size(), seconds);
  if (!csv.empty()) WriteText(csv, taskplan::FormatCsv(result));
  return static_cast<int>(ExitCode::kOk);
}

// Options of `qtree render`.
struct RenderArgs {
  std::string scene, plan, out_dir, camera, video;
  int fps = 30, width = 640, height = 480;
};

// Replays a plan's relocations in physics from the initial state and writes numbered frames,
// a keyframes sheet and the per-step outcome into args.out_dir (all or nothing).
int RenderPlan(const RenderArgs& args) {
  // every input is checked before any work
  scene::SceneSpec s = scene::LoadScene(args.scene);
  std::ifstream in(args.plan);
  if (!in) throw InputError({InputProblem{args.plan, 0, 0, "cannot open the plan file"}});
  ordered_json plan;
  try {
    plan = ordered_json::parse(in);
  } catch (const std::exception& e) {
    throw InputError({InputProblem{args.plan, 0, 0, std::string("not a JSON plan: ") + e.what()}});
  }
  if (!plan.contains("sequence") || !plan["sequence"].is_array() || plan["sequence"].empty()) {
    throw InputError({InputProblem{args.plan, 0, 0, "expected a non-empty \"sequence\" of object names"}});
  }
  taskplan::Sequence sequence;
  std::vector<InputProblem> problems;
  for (const auto& x : plan["sequence"]) {
    if (!x.is_string() || s.Find(x.get<std::string>()) == nullptr) {
      problems.push_back({args.plan, 0, 0, "\"sequence\" names " + x.dump() + ", not an object of " + args.scene});
    } else {
      sequence.push_back(x.get<std::string>());
    }
  }
  if (!problems.empty()) throw InputError(problems);
  if (args.fps < 1 || args.fps > 120) throw InputError("--fps: expected 1 to 120");
  if (args.width < 16 || args.height < 16 || args.width > 4096 || args.height > 4096) {
    throw InputError("--width/--height: expected 16 to 4096 pixels");
  }
  if (!args.video.empty() && std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    throw InputError("--video: ffmpeg is not installed");
  }
  const fs::path out(args.out_dir);
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw InputError({InputProblem{args.out_dir, 0, 0, "the output folder's parent does not exist"}});
  }
  // frames go to a scratch folder first, moved into place only when everything succeeded
  const fs::path scratch = parent / (".qtree-render-" + std::to_string(::getpid()));
  fs::remove_all(scratch, ec);
  if (!fs::create_directories(scratch, ec) || ec) {
    throw InputError({InputProblem{args.out_dir, 0, 0, "cannot write in the output folder"}});
  }
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code e;
      if (!dir.empty()) fs::remove_all(dir, e);
    }
  } cleanup{scratch};

  s.render_width = std::max(s.render_width, args.width);
  s.render_height = std::max(s.render_height, args.height);
  sim::World world(s);
  render::OffscreenRenderer renderer(world, args.width, args.height);
  const std::string camera = !args.camera.empty() ? args.camera : (s.cameras.empty() ? "" : s.cameras.front().name);
  int frame = 0;
  double next_time = 0.0;
  auto shoot = [&](const sim::World& w) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", frame++);
    render::WritePng(renderer.Render(w, camera), (scratch / name).string());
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
                                                          r.reason + ": " + r.detail}});
    }
    // the replay must reach the states planning reached
    if (plan.contains("steps") && plan["steps"].size() > k) {
      const auto& recorded = plan["steps"][k]["positions"];
      for (const auto& [name, p] : motion::ObjectPositions(world, s)) {
        if (!recorded.contains(name)) continue;
        const auto q = recorded[name].get<std::vector<double>>();
        const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
        if (d > 1e-4) {
          throw InputError({InputProblem{args.plan, 0, 0,
                                         "the replay diverged from the plan at step " +
                                             std::to_string(k + 1) + ": " + name + " is " +
                                             std::to_string(d * 1e3) + " mm from where planning put it"}});
        }
      }
    }
    keyframes.push_back(renderer.Render(world, camera));
    steps.push_back({{"object", object}, {"feasible", true}, {"detail", r.detail},
                     {"destination", r.destination}, {"control_steps", r.trajectory.size()}});
    std::fprintf(stderr, "render: step %zu/%zu %s relocated, %d frames\n", k + 1, sequence.size(),
                 object.c_str(), frame);
  }
  world.set_step_observer(nullptr);
  render::WritePng(render::ContactSheet(keyframes, std::min<int>(4, keyframes.size()), 2),
                   (scratch / "keyframes.png").string());
  ordered_json report;
  report["scene"] = args.scene;
  report["sequence"] = sequence;
  report["steps"] = steps;
  report["frames"] = frame;
  report["fps"] = args.fps;
  std::ofstream(scratch / "plan.json") << report.dump(2) << "\n";
  // into place: old frames out, new files in
  fs::create_directories(out, ec);
  if (ec) throw InputError({InputProblem{args.out_dir, 0, 0, "cannot create the output folder"}});
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string n = entry.path().filename().string();
    if (n.rfind("frame_", 0) == 0) fs::remove(entry.path(), ec);
  }
  for (const auto& entry : fs::directory_iterator(scratch)) {
    fs::rename(entry.path(), out / entry.path().filename(), ec);
    if (ec) throw InputError({InputProblem{args.out_dir, 0, 0, "cannot write in the output folder"}});
  }
  if (!args.video.empty()) {
    const std::string cmd = "ffmpeg -loglevel error -y -framerate " + std::to_string(args.fps) + " -i '" +
                            (out / "frame_%05d.png").string() + "' -pix_fmt yuv420p '" + args.video + "'";
    if (std::system(cmd.c_str()) != 0) throw InputError({InputProblem{args.video, 0, 0, "ffmpeg failed"}});
  }
  std::fprintf(stderr, "render: %d frames, keyframes.png and plan.json in %s\n", frame, args.out_dir.c_str());
  return static_cast<int>(ExitCode::kOk);
}

// The main job: check the scene, plan with H-eps-greedy on the physics oracle, and render the
// keyframes of the plan (before, after each relocation) to renders/<scene>/keyframes.png.
int MainJob(const std::string& path) {
  const int checked = SceneCheck(path, false);
  if (checked != 0) return checked;
  PlanArgs a;
  a.scene = path;
  std::printf("\nplanning with H-eps-greedy on the physics oracle (seed 1)\n");
  const scene::SceneSpec s = scene::LoadScene(path);
  PhysicsOracle oracle(s, RelocationOptionsOf(false));
  taskplan::QTreeOptions options = OptionsOf(a);
  const auto start = std::chrono::steady_clock::now();
  taskplan::QTree tree(&oracle, options);
  const taskplan::TrainingResult r = tree.Train([&](const taskplan::Progress& p) {
    PrintProgress(p, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  });
  const std::string seq = Joined(r.sequence, " -> ");
  std::printf("sequence: %s%s\nepisodes %d, oracle calls %d, %s\n", seq.empty() ? "(none)" : seq.c_str(),
              r.found ? "" : "  (target not reached)", r.episodes, r.oracle_calls,
              r.converged ? "steady state" : "stopped at Ep_max");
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

int Relocate(const std::string& path, const std::string& object, const std::string& after,
             bool json, bool no_physics) {
  const scene::SceneSpec s = scene::LoadScene(path);
  taskplan::Sequence prefix;
  std::string part;
  for (char c : after + ",") {
    if (c == ',') {
      if (!part.empty()) prefix.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  for (const std::string& name : prefix) {
    if (s.Find(name) == nullptr) throw InputError("--after: no object named '" + name + "' in " + path);
  }
  if (s.Find(object) == nullptr) throw InputError("--object: no object named '" + object + "' in " + path);
  PhysicsOracle oracle(s, RelocationOptionsOf(no_physics));
  const taskplan::Answer a = oracle.Ask(prefix, object);
  const motion::Relocation& r = oracle.last();
  if (a.reason == "prefix_infeasible") throw InputError("--after: " + r.detail);
  ordered_json j;
  j["object"] = object;
  j["after"] = prefix;
  j["feasible"] = a.feasible;
  j["reason"] = a.reason;
  j["detail"] = r.detail;
  j["blockers"] = a.blockers;
  if (a.feasible) j["destination"] = r.destination;
  j["physics"] = !no_physics;
  j["trajectory_steps"] = r.trajectory.size();
  j["timing"] = r.timing;
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s: %s%s%s (%s)\n", object.c_str(), a.feasible ? "feasible" : "infeasible",
                a.reason.empty() ? "" : ", ", a.reason.c_str(), r.detail.c_str());
    if (a.feasible) std::printf("  put at (%.3f, %.3f)\n", r.destination[0], r.destination[1]);
    for (const auto& set : a.blockers) std::printf("  blocked until relocated: %s\n", Joined(set, " + ").c_str());
  }
  return static_cast<int>(ExitCode::kOk);
}

}  // namespace

int Run(int argc, char** argv) {
  CLI::App app{"qtree: task-and-motion planning to grasp a target out of clutter (Q-Tree)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "qtree 0.1.0");
  int code = 0;

  // scene
  CLI::App* scene_cmd = app.add_subcommand("scene", "check, compose and generate scenes");
  scene_cmd->require_subcommand(1);
  std::string scene_path, out_path;
  bool json = false;
  CLI::App* check = scene_cmd->add_subcommand("check", "validate, compile, settle 1 s, summarise");
  check->add_option("SCENE", scene_path, "scene YAML file")->required();
  check->add_flag("--json", json, "print the summary as JSON");
  check->callback([&] { code = SceneCheck(scene_path, json); });
  CLI::App* mjcf = scene_cmd->add_subcommand("mjcf", "write the composed MJCF");
  mjcf->add_option("SCENE", scene_path, "scene YAML file")->required();
  mjcf->add_option("-o,--out", out_path, "output MJCF file")->required();
  mjcf->callback([&] { code = SceneMjcf(scene_path, out_path); });
  std::string camera;
  int width = 640, height = 480;
  double settle = 0.0;
  CLI::App* shot = scene_cmd->add_subcommand("render", "render the scene at rest to one PNG");
  shot->add_option("SCENE", scene_path, "scene YAML file")->required();
  shot->add_option("-o,--out", out_path, "output PNG file")->required();
  shot->add_option("--camera", camera, "camera name (default: the scene's first)");
  shot->add_option("--width", width, "pixels (default 640)");
  shot->add_option("--height", height, "pixels (default 480)");
  shot->add_option("--settle", settle, "seconds of physics before the picture (default 0)");
  shot->callback([&] { code = SceneRender(scene_path, out_path, camera, width, height, settle); });
  int obstacles = 5;
  uint64_t seed = 1;
  CLI::App* gen = scene_cmd->add_subcommand("generate", "write a random valid cluttered scene");
  gen->add_option("--obstacles", obstacles, "number of obstacles (1..16)")->required();
  gen->add_option("--seed", seed, "random seed")->required();
  gen->add_option("-o,--out", out_path, "output YAML file (default stdout)");
  gen->callback([&] { code = SceneGenerate(obstacles, seed, out_path); });

  // plan
  PlanArgs plan_args;
  auto add_plan_options = [&](CLI::App* cmd) {
    cmd->add_option("SCENE", plan_args.scene, "scene YAML file");
    cmd->add_option("--synthetic", plan_args.synthetic, "synthetic oracle YAML instead of a scene");
    cmd->add_option("--max-episodes", plan_args.max_episodes, "Ep_max (default 5000)");
    cmd->add_option("--beta", plan_args.beta, "steady-state threshold on Qbar (default 1e-3)");
    cmd->add_flag("--no-physics", plan_args.no_physics,
                  "scene oracle: plan and STPIK-check only, no MuJoCo run");
    cmd->add_option("--cache", plan_args.cache, "persistent oracle cache file");
    cmd->add_option("--steady-episodes", plan_args.steady_episodes,
                    "consecutive steady episodes that stop training (default 100)");
  };
  CLI::App* plan = app.add_subcommand("plan", "train a Q-Tree and print the optimal sequence");
  add_plan_options(plan);
  plan->add_option("--policy", plan_args.policy, "rnd, lrnd, hlrnd or heg (default heg)");
  plan->add_option("--seed", plan_args.seed, "random seed (default 1)");
  plan->add_flag("--json", plan_args.json, "print the result as JSON");
  plan->add_option("--out", plan_args.out, "also write the result JSON to this file");
  plan->add_flag("--quiet", plan_args.quiet, "no progress on stderr");
  plan->callback([&] { code = Plan(plan_args); });

  // exhaustive search, on a synthetic oracle (qtree analyze) or a scene (qtree scene analyze)
  for (CLI::App* analyze : {app.add_subcommand("analyze", "exhaustive search: optimum, xi, xi_t"),
                            scene_cmd->add_subcommand("analyze", "exhaustive search on a scene")}) {
    add_plan_options(analyze);
    analyze->add_flag("--json", plan_args.json, "print the result as JSON");
    analyze->callback([&] { code = Analyze(plan_args); });
  }

  int runs = 50, threads = 0;
  std::vector<std::string> policies = {"lrnd", "hlrnd", "heg"};
  std::string csv, plot;
  CLI::App* bench = app.add_subcommand("bench", "repeat trainings per policy (Tables 1-3)");
  add_plan_options(bench);
  bench->add_option("--runs", runs, "trainings per policy, seeds 1..runs (default 50)");
  bench->add_option("--policies", policies, "policies to compare (default lrnd hlrnd heg)");
  bench->add_option("--csv", csv, "write every run as CSV");
  bench->add_option("--plot", plot, "write Fig. 4 and 5 (1st*, episodes, MP calls) as PNG");
  bench->add_option("--threads", threads, "worker threads (default: all cores)");
  bench->callback([&] { code = Bench(plan_args, runs, policies, csv, plot, threads); });

  // one motion-layer call, and rendering a plan
  std::string object_name, after;
  bool no_physics = false;
  CLI::App* relocate = app.add_subcommand("relocate", "ask the motion layer one relocation");
  relocate->add_option("SCENE", scene_path, "scene YAML file")->required();
  relocate->add_option("--object", object_name, "object to relocate")->required();
  relocate->add_option("--after", after, "objects relocated before, in order (A,B,...)");
  relocate->add_flag("--json", json, "print the answer as JSON");
  relocate->add_flag("--no-physics", no_physics, "plan and STPIK-check only, no MuJoCo run");
  relocate->callback([&] { code = Relocate(scene_path, object_name, after, json, no_physics); });
  RenderArgs render_args;
  CLI::App* render = app.add_subcommand("render", "replay a plan in physics and render PNG frames");
  render->add_option("SCENE", render_args.scene, "scene YAML file")->required();
  render->add_option("--plan", render_args.plan, "plan JSON (qtree plan --out)")->required();
  render->add_option("-o,--out", render_args.out_dir, "output folder")->required();
  render->add_option("--fps", render_args.fps, "frames per simulated second (default 30)");
  render->add_option("--width", render_args.width, "pixels (default 640)");
  render->add_option("--height", render_args.height, "pixels (default 480)");
  render->add_option("--camera", render_args.camera, "camera name (default: the scene's first)");
  render->add_option("--video", render_args.video, "also encode an MP4 with ffmpeg");
  render->callback([&] { code = RenderPlan(render_args); });

  // the main job
  CLI::App* run = app.add_subcommand("run", "the main job: check, plan with physics, render");
  run->add_option("SCENE", scene_path, "scene YAML file")->required();
  run->callback([&] { code = MainJob(scene_path); });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : static_cast<int>(ExitCode::kBadInput);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kBadInput);
  } catch (const render::RenderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kBadInput);
  } catch (const sim::SimError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kBadInput);
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 70;
  }
  return code;
}

}  // namespace qtree::cli
