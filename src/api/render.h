// Drawing a plan (frames, keyframes, a top-view overview, a video) and the main job.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "api/options.h"
#include "api/plan.h"
#include "api/scene.h"

namespace qtree::api {

// What a drawing wrote.
struct RenderResult {
  std::string out_dir;  // frame_%05d.png, keyframes.png, overview.png, plan.json
  int frames = 0;
  int simulated = 0;    // moves simulated again (no recorded motion to draw)
  int drawn_ahead = 0;  // frames drawn while the plan was still being verified (the main job)
  double seconds = 0.0; // after the plan was made
  std::string video;    // the MP4 written, or ""

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("out_dir", &RenderResult::out_dir, "the frames, keyframes.png, overview.png, plan.json");
    v("frames", &RenderResult::frames, "frames drawn");
    v("simulated", &RenderResult::simulated, "moves simulated again (no recorded motion to draw)");
    v("drawn_ahead", &RenderResult::drawn_ahead, "frames drawn while the plan was being verified (run)");
    v("seconds", &RenderResult::seconds, "wall time after the plan was made");
    v("video", &RenderResult::video, "the MP4 written, or ''");
  }
};

// Draws the plan file `plan_path` (qtree plan --out) into `out_dir`, all or nothing: numbered
// frames, a keyframes sheet, the overview and plan.json. The moves come from options.cache's
// records when it holds them at options.fps, else from simulating the plan again; either way
// the objects must end where the plan says (InputError otherwise).
RenderResult Render(const Scene& scene, const std::string& plan_path, const std::string& out_dir,
                    const RenderOptions& options = {});
// The same for a plan made on this scene.
RenderResult Render(const Scene& scene, const PlanResult& plan, const std::string& out_dir,
                    const RenderOptions& options = {});

// The caption of a frame of step `step` (0-based; `steps` or more: after the plan).
std::string RenderCaption(size_t step, size_t steps, const std::string& object, const std::string& phase);

// Options of the main job.
struct RunOptions {
  std::string out;  // output folder ("": renders/<scene> in the current folder)
  // Hears the scene check before planning starts (the CLI prints it).
  std::function<void(const SceneReport&)> on_checked;
  bool quiet = false;  // no progress on stderr
  ProgressFn progress;  // hears the planning's progress (the lines are then not printed)
  // The plan found is executed again in this many perturbed worlds of the scene (its
  // `uncertainty:`, seeds world_seed on) while it is drawn: each move's k / K (0: none).
  // One world keeps the main job within its time goals (scenario 1: 15 s, 3: 30 s; two take
  // scenario 1 to about 15.5 s).
  int robust = 1;
  uint64_t world_seed = 1;
};

// What the main job did.
struct RunResult {
  SceneReport check;
  PlanResult plan;                 // the blocker-guided search on the physics oracle
  std::string target_reason;       // no plan: why the target cannot go first
  std::vector<std::vector<std::string>> target_blockers;
  std::string out_dir;             // where the drawing went (a plan found)
  RenderResult render;
  bool tree_drawn = false;         // tree.svg and tree.png (the search's questions) beside them

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("check", &RunResult::check, "how the scene settled");
    v("plan", &RunResult::plan, "the blocker-guided search on the physics oracle");
    v("target_reason", &RunResult::target_reason, "no plan: why the target cannot go first");
    v("target_blockers", &RunResult::target_blockers, "no plan: the target's blockers");
    v("out_dir", &RunResult::out_dir, "where the drawing went");
    v("render", &RunResult::render, "the drawing");
    v("tree_drawn", &RunResult::tree_drawn, "tree.svg and tree.png beside them");
  }

  std::string ToText() const;      // what `qtree run` prints after the check
  Outcome outcome() const { return plan.found ? Outcome::kFound : Outcome::kNotFound; }
};

// The main job: check the scene, plan with the blocker-guided search on the physics oracle,
// draw the plan into options.out.
RunResult Run(const Scene& scene, const RunOptions& options = {});

}  // namespace qtree::api
