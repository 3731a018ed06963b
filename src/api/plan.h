// Planning on a problem: a plan by any policy with its certificate (the analysis is in
// analyze.h, benches and synthetic problems in bench.h).
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "api/options.h"
#include "api/problem.h"
#include "api/relocate.h"
#include "taskplan/blocker_search.h"
#include "taskplan/explain.h"

namespace qtree::api {

using taskplan::Certificate;
using taskplan::Sequence;

// Where every object stood after one step of a plan (on a scene).
struct PlanStep {
  std::string object;                                             // the object relocated
  std::vector<std::pair<std::string, std::array<double, 3>>> positions;  // every object (m)
  std::vector<MarginFigure> margins;  // the move's in physics, beside their limits (when known)
  bool adjudicated = false;           // its verdict was the reference fidelity's (adjudicate_band)
};

// How a run ended, as the executable's exit code says it.
enum class Outcome {
  kFound = 0,         // a sequence reaches the target (or the analysis found one)
  kNotFound = 1,      // none reaches it (proven or not: see no_solution and the certificate)
  kLimitReached = 3,  // the time limit cut the run: the result is partial
};

// A plan: the sequence, whether it is proven optimal, and what it cost.
struct PlanResult {
  std::string source;           // the scene file, the synthetic file or the oracle's label
  std::string scene;            // the scene file when the problem is a scene (steps below)
  std::string policy;           // as asked ("search", "heg", ...)
  bool search = false;          // the blocker-guided planner (else a Q-Tree training)
  uint64_t seed = 1;
  Sequence sequence;            // the relocations, target last
  bool found = false;           // the sequence reaches the target
  std::optional<bool> optimal;  // proven optimal (true), proven not (false), unknown (none)
  bool no_solution = false;     // search: proven that no sequence reaches the target
  Certificate certificate;      // search: what the optimum's proof rests on
  int oracle_calls = 0;         // distinct questions asked (the paper's MP_call)
  int rounds = 0;               // search: batches of questions
  int named_objects = 0;        // search: distinct objects the blockers named
  bool count_optimal = false;   // search: optimal_sequences was asked for
  int64_t optimal_sequences = 0;  // search with count_optimal: xi* (0: not known)
  // a training's figures
  int episodes = 0;
  int first_optimal_episode = -1;  // 1st* (-1: never, or the optimum unproven)
  bool converged = false;          // stopped at steady state
  std::string stopped;             // the limit that cut it, or ""
  int tree_nodes = 0;
  double final_epsilon = 0.0;
  double qbar_final = 0.0;
  Sequence optimum;                // the certified optimum the training is judged against
  Certificate optimum_certificate;
  int optimum_search_calls = 0;
  // the lazy proof (search on a scene with physics): proven on the kinematic layer, every move
  // of the sequence executed in physics after exactly its prefix
  bool lazy = false;
  int physics_calls = 0;           // moves asked of physics to verify candidate plans
  int physics_audit_calls = 0;     // the target asked of physics after the plan's shorter prefixes
  int kinematic_calls = 0;         // questions the kinematic layer computed
  int verifications = 0;           // candidate plans sent to physics
  struct Refusal {
    Sequence prefix;
    std::string object, reason;
    std::vector<std::vector<std::string>> blockers;
  };
  std::vector<Refusal> physics_refusals;  // kinematically allowed moves physics refused
  std::vector<Refusal> contradictions;    // the target, refused kinematically, allowed in physics
  std::vector<Refusal> refused;           // search: every refusal its oracle answered (the kinematic one when lazy)
  // a proven "no": the requirements that close the target off and the objects to move by hand
  taskplan::NoSolutionExplanation explanation;
  std::vector<PlanStep> steps;     // on a scene, when found: the objects after each step
  double seconds = 0.0;            // wall time of the search or the training
  bool limited = false;            // cut by the time limit: partial
  // the search's questions (or the learned Q-Tree) as Graphviz DOT, tree_depth levels: what
  // --tree draws (not in the JSON)
  std::string tree_dot;

  // The JSON of `qtree plan --json`.
  std::string ToJson() const;
  // What `qtree plan` prints.
  std::string ToText() const;
  Outcome outcome() const;
};

// Plans on the problem with options.policy: a Q-Tree training followed by the certifying
// search (for the optimality flag and 1st*), or the blocker-guided search alone. Loads and
// saves options.cache; progress to options.progress, else on stderr unless options.quiet.
// Throws InputError on bad options, Interrupted on Ctrl-C (the cache kept).
PlanResult Plan(const Problem& problem, const PlanOptions& options);

}  // namespace qtree::api
