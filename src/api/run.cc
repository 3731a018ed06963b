// The main job: check the scene, plan with physics by the blocker-guided search, draw the plan
// and its report page.
#include <nlohmann/json.hpp>

#include <exception>
#include <filesystem>
#include <thread>

#include "api/frames.h"
#include "api/internal.h"
#include "api/plan_support.h"
#include "api/render.h"
#include "api/robust.h"
#include "api/util.h"
#include "common/error.h"
#include "common/files.h"
#include "common/format.h"
#include "oracle/physics_oracle.h"

namespace qtree::api {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using oracle::PhysicsOracle;

namespace {

// The frame rate of the main job's drawing.
constexpr int kMainJobFps = 10;

// How the main job draws its plan into `out_dir`.
RenderOptions MainJobDrawing(const std::string& out_dir, const RunOptions& options) {
  RenderOptions ro;
  ro.fps = kMainJobFps;
  ro.width = 480;
  ro.height = 360;
  ro.quiet = options.quiet;
  ro.progress = options.progress;
  if (!FindProgram("ffmpeg").empty()) ro.video = (fs::path(out_dir) / "plan.mp4").string();
  return ro;
}

// Draws r's plan (RenderSteps into r->out_dir) while `robust` judges what is left of it in its
// perturbed worlds on another thread, on the cores the drawing leaves; the plan then carries
// each move's k / K. Throws what either met.
RenderResult DrawWhileJudging(const Scene& scene, const std::string& plan_path, const RenderOptions& ro,
                              PhysicsOracle* oracle, FramesAhead* ahead, RobustAhead* robust, RunResult* r) {
  PlanResult judged = r->plan;
  std::exception_ptr judging_failed;
  std::thread judging([&] {
    try {
      robust->Judge(&judged);
    } catch (...) {
      judging_failed = std::current_exception();
    }
  });
  RenderResult drawn;
  try {
    drawn = RenderSteps(scene, r->plan.sequence, r->plan.steps, plan_path, r->out_dir, ro, oracle, ahead);
  } catch (...) {
    judging.join();
    throw;
  }
  judging.join();
  if (judging_failed) std::rethrow_exception(judging_failed);
  r->plan = std::move(judged);
  return drawn;
}

}  // namespace

RunResult Run(const Scene& scene, const RunOptions& options) {
  if (!(options.robust >= 0 && options.robust <= 1000)) {
    throw InputError(Format("robust: expected 0 (none) to 1000 perturbed worlds, got %d", options.robust));
  }
  RunResult r;
  r.check = CheckScene(scene);
  if (options.on_checked) options.on_checked(r.check);
  const scene::SceneSpec& s = scene.spec();
  motion::RelocationOptions relocation;
  relocation.record_fps = kMainJobFps;  // the moves' frames, drawn by the render below
  PhysicsOracle oracle(s, relocation, 2);
  PlanOptions plan_options;
  plan_options.policy = "search";
  plan_options.quiet = options.quiet;
  plan_options.progress = options.progress;
  r.out_dir = !options.out.empty() ? options.out : (fs::path("renders") / s.name).string();
  fs::create_directories(r.out_dir);
  const bool graphviz = !FindProgram("dot").empty();
  if (graphviz) plan_options.tree = (fs::path(r.out_dir) / "tree.dot").string();
  const RenderOptions ro = MainJobDrawing(r.out_dir, options);
  // the frames of each move are drawn as soon as physics has verified it, on the core the
  // verification (one move after another) leaves free
  FramesAhead ahead(s, ro, r.out_dir);
  // each move's k / K in perturbed worlds, judged beside the frames as soon as it is verified
  PlanOptions worlds_options = plan_options;
  worlds_options.robust = options.robust;
  worlds_options.world_seed = options.world_seed;
  RobustAhead robust(Problem::OfScene(scene), worlds_options);
  r.plan = PlanLazily(Problem::OfScene(scene), plan_options, &oracle, nullptr,
                      [&](const taskplan::Sequence& candidate, size_t verified) {
                        robust.Offer(candidate, verified);
                        std::vector<motion::MotionRecord> records;
                        for (size_t k = 1; k <= verified; ++k) {
                          const motion::MotionRecord* m =
                              oracle.RecordOf(taskplan::Sequence(candidate.begin(), candidate.begin() + k));
                          if (m == nullptr) break;
                          records.push_back(*m);
                        }
                        ahead.Offer(candidate, std::move(records));
                      });
  r.tree_drawn = graphviz;
  if (graphviz) {
    // the search's questions as a picture, beside the keyframes
    const std::string dot = ReadFile(plan_options.tree);
    WriteTreePicture(dot, (fs::path(r.out_dir) / "tree.svg").string());
    WriteTreePicture(dot, (fs::path(r.out_dir) / "tree.png").string());
  }
  if (!r.plan.found) {
    const taskplan::Answer t = oracle.Ask({}, s.target.name);
    r.target_reason = t.reason;
    r.target_blockers = t.blockers;
    return r;
  }
  // render the plan (frames, keyframes, plan.json) by replaying it in physics
  ordered_json plan_json;
  plan_json["sequence"] = r.plan.sequence;
  plan_json["certificate"] = CertificateJson(r.plan.certificate);
  plan_json["steps"] = StepsJson(r.plan.steps);
  const std::string plan_path = (fs::path(r.out_dir) / "plan_trained.json").string();
  WriteText(plan_path, plan_json.dump(2) + "\n");
  r.render = DrawWhileJudging(scene, plan_path, ro, &oracle, &ahead, &robust, &r);
  WriteText((fs::path(r.out_dir) / "plan_result.json").string(), r.plan.ToJson() + "\n");
  WriteText((fs::path(r.out_dir) / "index.html").string(), ReportPage(r, oracle));
  return r;
}

std::string RunResult::ToText() const {
  const std::string seq = Joined(plan.sequence, " -> ");
  std::string proof = !plan.found ? "not found" : plan.certificate.proven ? "proven (" + plan.certificate.method : "not proven";
  if (plan.found && plan.certificate.proven) {
    if (!plan.certificate.assumptions.empty()) proof += ", assuming " + Joined(plan.certificate.assumptions, " and ");
    proof += ")";
  }
  if (!plan.found && plan.no_solution && plan.certificate.proven) proof = "none exists (proven)";
  std::string t = Format("sequence: %s\noracle calls %d in %d rounds, %.1f s; optimum %s\n",
                         seq.empty() ? "(none)" : seq.c_str(), plan.oracle_calls, plan.rounds, plan.seconds,
                         proof.c_str());
  for (const std::string& v : plan.certificate.violations) t += "  assumption broken: " + v + "\n";
  if (plan.lazy) {
    t += Format("proven on the kinematic layer (%d calls), verified in physics: %d physics calls, %zu refused, %d audit\n",
                plan.kinematic_calls, plan.physics_calls, plan.physics_refusals.size(), plan.physics_audit_calls);
  }
  if (!plan.found && plan.no_solution && plan.certificate.proven) {
    t += "proven: no sequence reaches the target";
    t += plan.explanation.found ? ", because\n" + plan.explanation.ToText() : "\n";
    return t;
  }
  if (!plan.found) {
    t += "the target from the start: " + target_reason;
    for (const auto& set : target_blockers) t += "; blocked until " + Joined(set, " + ");
    t += "\n";
    return t;
  }
  t += plan.RobustText();
  t += Format("rendered: %s (index.html, frames, keyframes.png, overview.png, plan.json%s%s)\n", out_dir.c_str(),
              render.video.empty() ? "" : ", plan.mp4", tree_drawn ? ", tree.svg, tree.png" : "");
  return t;
}

}  // namespace qtree::api
