// The options of qtree's operations: plain structs, each field listed once (Fields), from which
// the command-line flags, the options files (YAML or JSON), the JSON written back, the cache key
// and the Python keywords all come.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api/progress.h"

namespace qtree::api {

// Options of a plan, an analysis or a relocation question on a problem: the oracle, the
// limits and, for plan, the policy and its training.
struct PlanOptions {
  std::string policy = "search";  // search (the blocker-guided planner), or a Q-Tree policy: rnd, lrnd, hlrnd, heg, bheg
  uint64_t seed = 1;            // random seed of a training
  int max_episodes = 5000;      // Ep_max
  double beta = 1e-3;           // steady-state threshold on |Qbar(k) - Qbar(k-1)| (Eq. 11)
  int steady_episodes = 100;    // consecutive steady episodes that stop a training
  std::string steady_test = "nodes";  // a steady episode: "nodes" (no node added and Eq. 11) or "qbar" (Eq. 11 alone)
  std::string update_order = "backward";  // Eq. 5 on an episode's known edges: at its end, last edge first; or "forward", as visited
  std::string rnd_reading = "frontier";  // RND: "frontier" (a random frontier node's actions all asked) or "walk" (one random action after another)
  bool lookahead = false;       // search: ask the plan's unasked objects in the same batch
  bool count_optimal = false;   // search: also count the optimum's sequences (xi*)
  bool no_physics = false;      // scene oracle: plan and STPIK-check only, no MuJoCo run
  // search on a scene with physics: "lazy" (search and prove on the kinematic layer, verify the
  // plan's moves in physics) or "physics" (every question asked of physics)
  std::string proof = "lazy";
  bool lazy = false;            // a Q-Tree policy on a scene with physics: explore on the kinematic layer
  int oracle_threads = 2;       // scene oracle: physics worlds answering a batch at once
  double adjudicate_band = 0.15; // scene oracle: a verdict within this share of a limit is run again at reference_step
  double reference_step = 0.0005;  // s: the step of those runs
  // scene with physics: each move of the plan executed again in this many perturbed worlds (the
  // scene's uncertainty, scene/perturb.h), in order, to count where it holds (0: none)
  int robust = 0;
  uint64_t world_seed = 1;      // the first perturbed world's seed (the others follow it)
  // with robust: a move of a candidate plan that holds in fewer than this share of the perturbed
  // worlds reaching it is refused as fragile, and the search plans around it (0: none)
  double min_success = 0.0;
  // analysis: "level" (every feasible prefix of a length in one batch: wide batches for threads
  // and workers), "prefix" (a batch per prefix, the freshest states), "children" (a prefix's
  // feasible children's questions in one batch) or "auto" (by level, but by children on a
  // scene with physics, whose whole states a level would evict)
  std::string analysis_batches = "auto";
  std::string cache;            // persistent oracle cache file ("": none)
  double time_limit = 0.0;      // s; 0: none
  double memory_limit = 2048.0; // MB of data the run may hold; 0: none
  bool quiet = false;           // no progress on stderr
  std::string tree;             // also draw the tree (Q-Tree, or the search's questions): .svg, .png, .dot
  int tree_depth = 4;           // levels of the tree drawn (deeper nodes counted)
  // hears every progress event (the lines are then not printed); not an option of the files
  ProgressFn progress;

  // Each field: visit(name, member, help).
  template <class V>
  static void Fields(V& v) {
    v("policy", &PlanOptions::policy,
      "rnd, lrnd, hlrnd, heg (the paper's), bheg (blocker-informed heg) or search (the blocker-guided planner)");
    v("seed", &PlanOptions::seed, "random seed of a training");
    v("max_episodes", &PlanOptions::max_episodes, "Ep_max");
    v("beta", &PlanOptions::beta, "steady-state threshold on Qbar");
    v("steady_episodes", &PlanOptions::steady_episodes, "consecutive steady episodes that stop training");
    v("steady_test", &PlanOptions::steady_test,
      "a steady episode: nodes (adds no node and moves Qbar by at most beta) or qbar (Eq. 11 alone)");
    v("update_order", &PlanOptions::update_order,
      "Eq. 5 on an episode's known edges: backward (at its end, from the last edge) or forward (as visited)");
    v("rnd_reading", &PlanOptions::rnd_reading,
      "RND: frontier (a random node of the frontier has all its actions asked) or walk (one random action after another, a refusal skipped)");
    v("lookahead", &PlanOptions::lookahead,
      "search: ask the plan's unasked objects in the same batch (more calls, fewer rounds)");
    v("count_optimal", &PlanOptions::count_optimal,
      "search: also count the optimum's sequences (asks the target after every feasible prefix one shorter)");
    v("no_physics", &PlanOptions::no_physics, "scene oracle: plan and STPIK-check only, no MuJoCo run");
    v("proof", &PlanOptions::proof,
      "search on a scene with physics: lazy (prove on the kinematic layer, verify the plan in physics) or physics");
    v("lazy", &PlanOptions::lazy,
      "a Q-Tree policy on a scene with physics: explore on the kinematic layer, execute the final sequence in physics");
    v("oracle_threads", &PlanOptions::oracle_threads, "scene oracle: physics worlds answering a batch at once");
    v("adjudicate_band", &PlanOptions::adjudicate_band,
      "scene oracle: a move whose verdict came within this share of a limit is judged again at --reference-step (0: off)");
    v("reference_step", &PlanOptions::reference_step, "scene oracle: the physics step (s) of those runs");
    v("robust", &PlanOptions::robust,
      "scene with physics: execute the plan's moves again in this many perturbed worlds and count where each holds");
    v("world_seed", &PlanOptions::world_seed, "the first perturbed world's seed (the others follow it)");
    v("min_success", &PlanOptions::min_success,
      "with robust: refuse as fragile a move holding in fewer than this share of the perturbed worlds (0: none)");
    v("analysis_batches", &PlanOptions::analysis_batches,
      "analysis: level (a level's prefixes in one batch), children (a prefix's children in one), prefix (a batch per prefix) or auto (level, children with physics); the same answers");
    v("cache", &PlanOptions::cache, "persistent oracle cache file");
    v("time_limit", &PlanOptions::time_limit, "stop after this many seconds, the cache kept (0: none)");
    v("memory_limit", &PlanOptions::memory_limit, "MB of data the run may hold (0: none)");
    v("quiet", &PlanOptions::quiet, "no progress on stderr");
    v("tree", &PlanOptions::tree,
      "also draw the learned Q-Tree (or the search's questions) with Graphviz: FILE.svg, FILE.png or FILE.dot");
    v("tree_depth", &PlanOptions::tree_depth, "levels of the tree drawn (deeper nodes are counted)");
  }
  // Throws InputError naming the first bad field.
  void Validate() const;
};

// Options of a bench: trainings repeated per policy (the paper's Tables 1-3).
struct BenchOptions : PlanOptions {
  int runs = 50;                                               // trainings per policy
  uint64_t first_seed = 1;                                     // seeds first_seed .. first_seed + runs - 1
  std::vector<std::string> policies = {"lrnd", "hlrnd", "heg"};  // policies compared
  std::string csv;                                             // every run as CSV ("": none)
  std::string plot;                                            // Fig. 4 and 5 as PNG ("": none)
  int threads = 0;                                             // worker threads (0: all cores)
  bool count = false;                                          // also count the feasible sequences

  template <class V>
  static void Fields(V& v) {
    PlanOptions::Fields(v);
    v("runs", &BenchOptions::runs, "trainings per policy");
    v("first_seed", &BenchOptions::first_seed, "the first run's seed (the runs take the seeds after it)");
    v("policies", &BenchOptions::policies, "policies to compare");
    v("csv", &BenchOptions::csv, "write every run as CSV");
    v("plot", &BenchOptions::plot, "write Fig. 4 and 5 (1st*, episodes, MP calls) as PNG");
    v("threads", &BenchOptions::threads, "worker threads (0: all cores)");
    v("count", &BenchOptions::count, "also count the feasible sequences (xi, as analyze does)");
  }
  void Validate() const;
};

// Options of a trajectory export.
struct TrajectoryOptions {
  double rate = 100.0;  // samples per second of motion (Hz), at most one per physics step
  bool quiet = false;   // no progress on stderr

  template <class V>
  static void Fields(V& v) {
    v("rate", &TrajectoryOptions::rate, "samples per second of motion (Hz), at most one per physics step");
    v("quiet", &TrajectoryOptions::quiet, "no progress on stderr");
  }
  void Validate() const;
};

// Options of a drawing of a plan.
struct RenderOptions {
  int fps = 30;            // frames per simulated second
  int width = 640;         // pixels
  int height = 480;        // pixels
  std::string camera;      // camera name ("": the scene's first)
  std::string video;       // also encode an MP4 here with ffmpeg ("": none)
  int threads = 2;         // one draws the frames, the others (at least one) encode them
  std::string cache;       // an oracle cache (plan --cache) whose motion records are drawn
  bool quiet = false;      // no progress on stderr
  ProgressFn progress;     // hears the drawing's end (its line then not printed)

  template <class V>
  static void Fields(V& v) {
    v("fps", &RenderOptions::fps, "frames per simulated second");
    v("width", &RenderOptions::width, "pixels");
    v("height", &RenderOptions::height, "pixels");
    v("camera", &RenderOptions::camera, "camera name (default: the scene's first)");
    v("video", &RenderOptions::video, "also encode an MP4 with ffmpeg (tools/setup ffmpeg installs it)");
    v("threads", &RenderOptions::threads, "threads: one draws, the others encode PNGs");
    v("cache", &RenderOptions::cache, "the oracle cache of plan --cache: draw its recorded moves");
    v("quiet", &RenderOptions::quiet, "no progress on stderr");
  }
  void Validate() const;
};

// Options of a fidelity study (`qtree scene fidelity`).
struct FidelityOptions {
  bool plan = false;         // the plan's moves only (else every physics question of the lazy analysis)
  double finest = 0.00025;   // s: the ladder halves the scene's step down to this
  bool ends_only = false;    // the ladder's ends only: the scene's step and the finest (then the reference)
  int oracle_threads = 2;    // physics worlds answering at each rung
  double adjudicate_band = 0.15;   // the production rung's (PlanOptions::adjudicate_band)
  double reference_step = 0.0005;  // s
  bool quiet = false;        // no progress on stderr
  ProgressFn progress;       // hears the rungs and the analysis under them (the lines not printed)

  template <class V>
  static void Fields(V& v) {
    v("plan", &FidelityOptions::plan, "the plan's moves only (default: every physics question of the analysis)");
    v("finest", &FidelityOptions::finest, "the finest step of the ladder (s): the scene's step halved down to it");
    v("ends_only", &FidelityOptions::ends_only,
      "the ladder's two ends only: the scene's step and --finest, then the reference (no order, no extrapolation)");
    v("oracle_threads", &FidelityOptions::oracle_threads, "physics worlds answering at each rung");
    v("adjudicate_band", &FidelityOptions::adjudicate_band,
      "the production rung judges a move within this share of a limit again at --reference-step (0: off)");
    v("reference_step", &FidelityOptions::reference_step, "the step (s) of those runs");
    v("quiet", &FidelityOptions::quiet, "no progress on stderr");
  }
  void Validate() const;
};

// Options of one relocation question.
struct RelocateOptions {
  bool no_physics = false;  // plan and STPIK-check only, no MuJoCo run
  int record_fps = 0;       // keep the motion's frames at this rate (0: none)
  double adjudicate_band = 0.15;   // a verdict within this share of a limit is judged again at reference_step
  double reference_step = 0.0005;  // s

  template <class V>
  static void Fields(V& v) {
    v("no_physics", &RelocateOptions::no_physics, "plan and STPIK-check only, no MuJoCo run");
    v("record_fps", &RelocateOptions::record_fps, "keep the motion's frames at this rate (0: none)");
    v("adjudicate_band", &RelocateOptions::adjudicate_band,
      "a move whose verdict came within this share of a limit is judged again at --reference-step (0: off)");
    v("reference_step", &RelocateOptions::reference_step, "the physics step (s) of those runs");
  }
  void Validate() const;
};

// Reads options from a YAML or JSON file (a map of field names) into *options, over the values
// it holds; throws InputError naming the file, the line and every problem (unknown keys, wrong
// types), then validates.
template <class Options>
void ReadOptionsFile(const std::string& path, Options* options);
// The same from text (`label` names it in messages).
template <class Options>
void ReadOptionsText(const std::string& text, const std::string& label, Options* options);
// The options as a JSON object (every field, in Fields order).
template <class Options>
std::string OptionsToJson(const Options& options);

}  // namespace qtree::api
