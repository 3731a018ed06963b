// Planning on a problem: a plan by any policy with its certificate, the exhaustive analysis,
// benches of repeated trainings, synthetic problems.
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
#include "taskplan/bench.h"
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

// The exhaustive analysis: the optimum, how many sequences are optimal (xi*) and feasible (xi)
// of xi_t (Eq. 7), by sets on a set-dependent oracle, else by enumeration.
struct AnalysisResult {
  std::string source;
  size_t obstacles = 0;
  std::string method;                // "sets" or "enumeration"
  std::string oracle;                // what the counts rest on: physics, kinematic, synthetic, custom
  std::optional<bool> solvable;      // none: cut short before any sequence reached the target
  Sequence optimal;                  // a shortest feasible sequence, target last
  int optimal_level = 0;
  std::optional<long double> optimal_sequences;  // xi* (none: out of reach)
  std::optional<long double> feasible_sequences; // xi (none: out of reach)
  double xi_t = 0.0;
  std::optional<long double> oracle_calls;       // none: out of reach
  bool truncated = false;
  std::string count_out_of_reach;    // sets: why the count is out of reach
  std::optional<Certificate> certificate;  // sets: the certified search's
  // enumeration: answers that broke monotonicity (refused after a prefix extending one where
  // it was feasible), and the first few
  std::optional<int64_t> monotonicity_violations;
  std::vector<std::string> violation_examples;
  std::string stopped;               // the limit that cut it, or ""
  bool limited = false;
  // with physics: "lazy" (physics asked only what the kinematic layer allows, its refusals
  // taken as physics's, assuming the relaxation) or "physics" (every question asked of physics)
  std::string proof;
  int physics_questions = 0;         // lazy: questions asked of physics
  int kinematic_refusals = 0;        // lazy: questions the kinematic layer refused
  int kinematic_unreached = 0;       // lazy: of physics's, behind a prefix the kinematic layer refused
  // with physics: per quantity, the feasible move that came closest to its limit
  std::vector<MarginFigure> worst_margins;
  int adjudicated = 0;               // with physics: moves judged again at the reference fidelity

  std::string ToJson() const;  // `qtree analyze --json`
  std::string ToText() const;  // `qtree analyze`
  Outcome outcome() const;

 private:
  // A count over xi_t as JSON (null when out of reach).
  nlohmann::ordered_json RatioJson(const std::optional<long double>& count) const;
};

AnalysisResult Analyze(const Problem& problem, const PlanOptions& options);

// The two layers of a scene asked the same questions (`scene analyze --compare`): the lazy
// proof assumes physics refuses every move the kinematic layer refuses.
struct LayerComparison {
  std::string source;
  int questions = 0;          // the kinematic layer's exhaustive analysis asked these
  int compared = 0;           // also asked of physics (their prefix executed in physics)
  int prefix_unreached = 0;   // physics refused a step of their prefix
  int agree = 0;
  struct Case {
    Sequence prefix;
    std::string object, kinematic_reason, physics_reason;
  };
  std::vector<Case> kinematic_yes_physics_no;  // expected, harmless to the proof
  std::vector<Case> kinematic_no_physics_yes;  // breaks the lazy proof's assumption
  bool truncated = false;

  std::string ToJson() const;
  std::string ToText() const;
  // The relaxation holds on every question compared.
  bool relaxation_holds() const { return kinematic_no_physics_yes.empty(); }
};

LayerComparison CompareLayers(const Scene& scene, const PlanOptions& options);

// A bench: every run, the per-policy summary and its table.
struct BenchResult {
  std::vector<taskplan::BenchRun> runs;  // the finished ones
  size_t planned = 0;                    // runs asked for
  std::vector<taskplan::PolicySummary> summary;
  int optimal_level = 0;                 // of the certified optimum
  bool optimum_proven = false;
  double seconds = 0.0;
  std::map<std::string, std::array<double, 3>> published;  // the paper's figures, when a paper fit

  std::string Table() const;  // the paper's table, as `qtree bench` prints it
  std::string Csv() const;    // every run
  bool limited() const { return runs.size() < planned; }
};

// Trains options.runs times per policy (seeds 1..runs); writes options.csv and options.plot.
BenchResult Bench(const Problem& problem, const BenchOptions& options);

// A random synthetic problem whose unique optimum has `level` relocations; its YAML text.
struct SyntheticText {
  std::string yaml;
  Sequence optimum;
  int tries = 0;
};
SyntheticText GenerateSynthetic(int objects, int level, uint64_t seed);

}  // namespace qtree::api
