// The planning commands: plan, analyze, bench and synth generate, and what the main job and
// render share with them.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "oracle/physics_oracle.h"
#include "motion/relocator.h"
#include "taskplan/blocker_search.h"
#include "taskplan/oracle.h"

namespace qtree::cli {

using oracle::PhysicsOracle;

// Options shared by plan, analyze and bench.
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
  bool lookahead = false;  // search: ask the plan's unasked objects in the same batch
  bool count_optimal = false;  // search: also count the optimum's sequences (xi*)
  int threads = 2;         // physics oracle: worlds answering a batch at once (both cores)
  double time_limit = 0.0;      // s; 0: none
  double memory_limit = 2048.0; // MB of data (heap); 0: none
};

// The frame rate at which a scene's oracle with a cache records its moves (render's default).
constexpr int kRecordFps = 30;

// The relocation options of the physics oracle (physics on or off).
motion::RelocationOptions RelocationOptionsOf(bool no_physics);

// The blocker-guided planner on `oracle`, with a progress line per round on stderr when `show`;
// `count_optimal`: SearchOptions::count_optimal.
taskplan::SearchResult Certified(taskplan::FeasibilityOracle* oracle, bool lookahead, bool show,
                                 bool count_optimal = false);

// The certificate as JSON.
nlohmann::ordered_json CertificateJson(const taskplan::Certificate& c);

// Where every object stands after each step of a plan (for replays to compare against).
nlohmann::ordered_json StepsOf(PhysicsOracle* oracle, const taskplan::Sequence& sequence);

int Plan(const PlanArgs& a);
int Analyze(const PlanArgs& a);
int Bench(const PlanArgs& a, int runs, const std::vector<std::string>& policy_names,
          const std::string& csv, const std::string& plot, int threads, bool count);
int SynthGenerate(int objects, int level, uint64_t seed, const std::string& out);

// Adds plan, analyze (and `scene analyze` to scene_cmd), bench and synth to the app; a
// command's exit code goes to *code.
void AddPlanCommands(CLI::App& app, CLI::App* scene_cmd, int* code);

}  // namespace qtree::cli
