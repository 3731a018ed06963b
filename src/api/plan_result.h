// A plan's result: the sequence, its certificate, what it cost, and where every object stood
// after each step (the result's JSON and text in plan_result.cc).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
  // in perturbed worlds (PlanOptions::robust): how many reached this move (every move before it
  // held there), in how many it held, what refused it in the others ("world 3: no_ik ..."), and
  // each margin at its worst over the worlds
  int robust_worlds = 0;
  int robust_held = 0;
  std::vector<std::string> robust_failures;
  std::vector<MarginFigure> robust_worst;

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("object", &PlanStep::object, "the object relocated");
    v("positions", &PlanStep::positions, "every object's position after the step (m)");
    v("margins", &PlanStep::margins, "the move's margins in physics (when known)");
    v("adjudicated", &PlanStep::adjudicated, "its verdict was the reference fidelity's");
    v("robust_worlds", &PlanStep::robust_worlds, "perturbed worlds that reached this move");
    v("robust_held", &PlanStep::robust_held, "of them, those where it held");
    v("robust_failures", &PlanStep::robust_failures, "what refused it in the others");
    v("robust_worst", &PlanStep::robust_worst, "each margin at its worst over the perturbed worlds");
  }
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
  std::string arm;              // the arm the plan is for, when the scene names another than the Jaco2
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
  int robust_worlds = 0;           // perturbed worlds the plan was executed in again (PlanOptions::robust)
  uint64_t world_seed = 1;         // the first one's seed
  int robust_plan_held = 0;        // those where every move held
  int physics_audit_calls = 0;     // the target asked of physics after the plan's shorter prefixes
  int kinematic_calls = 0;         // questions the kinematic layer computed
  int verifications = 0;           // candidate plans sent to physics
  struct Refusal {
    Sequence prefix;
    std::string object, reason;
    std::vector<std::vector<std::string>> blockers;

    // Each field: visit(name, member, help): the Python attributes come from it.
    template <class V>
    static void Fields(V& v) {
      v("prefix", &Refusal::prefix, "the objects relocated before");
      v("object", &Refusal::object, "the object refused");
      v("reason", &Refusal::reason, "why (a RelocationStatus name)");
      v("blockers", &Refusal::blockers, "the sets of objects in the way");
    }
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

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("source", &PlanResult::source, "the scene file, the synthetic file or the oracle's label");
    v("scene", &PlanResult::scene, "the scene file when the problem is a scene");
    v("arm", &PlanResult::arm, "the arm the plan is for, when the scene names another than the Jaco2");
    v("policy", &PlanResult::policy, "as asked: search, heg, ...");
    v("search", &PlanResult::search, "the blocker-guided planner (else a Q-Tree training)");
    v("seed", &PlanResult::seed, "the training's random seed");
    v("sequence", &PlanResult::sequence, "the relocations, target last");
    v("found", &PlanResult::found, "the sequence reaches the target");
    v("optimal", &PlanResult::optimal, "proven optimal (True), proven not (False), unknown (None)");
    v("no_solution", &PlanResult::no_solution, "search: proven that no sequence reaches the target");
    v("certificate", &PlanResult::certificate, "search: what the optimum's proof rests on");
    v("oracle_calls", &PlanResult::oracle_calls, "distinct questions asked (the paper's MP_call)");
    v("rounds", &PlanResult::rounds, "search: batches of questions");
    v("named_objects", &PlanResult::named_objects, "search: distinct objects the blockers named");
    v("count_optimal", &PlanResult::count_optimal, "search: optimal_sequences was asked for");
    v("optimal_sequences", &PlanResult::optimal_sequences, "search with count_optimal: xi* (0: not known)");
    v("episodes", &PlanResult::episodes, "a training's episodes");
    v("first_optimal_episode", &PlanResult::first_optimal_episode, "1st* (-1: never, or the optimum unproven)");
    v("converged", &PlanResult::converged, "the training stopped at steady state");
    v("stopped", &PlanResult::stopped, "the limit that cut it, or ''");
    v("tree_nodes", &PlanResult::tree_nodes, "nodes of the learned Q-Tree");
    v("final_epsilon", &PlanResult::final_epsilon, "the exploration's epsilon at the end");
    v("qbar_final", &PlanResult::qbar_final, "Qbar at the end (Eq. 10)");
    v("optimum", &PlanResult::optimum, "the certified optimum a training is judged against");
    v("optimum_certificate", &PlanResult::optimum_certificate, "that optimum's certificate");
    v("optimum_search_calls", &PlanResult::optimum_search_calls, "the oracle calls of the search that certified it");
    v("lazy", &PlanResult::lazy, "proven on the kinematic layer, every move of the plan executed in physics");
    v("physics_calls", &PlanResult::physics_calls, "lazy: moves asked of physics to verify candidate plans");
    v("robust_worlds", &PlanResult::robust_worlds, "perturbed worlds the plan was executed in again");
    v("world_seed", &PlanResult::world_seed, "the first perturbed world's seed");
    v("robust_plan_held", &PlanResult::robust_plan_held, "perturbed worlds where every move held");
    v("physics_audit_calls", &PlanResult::physics_audit_calls, "lazy: the target asked of physics after the plan's shorter prefixes");
    v("kinematic_calls", &PlanResult::kinematic_calls, "lazy: questions the kinematic layer computed");
    v("verifications", &PlanResult::verifications, "lazy: candidate plans sent to physics");
    v("physics_refusals", &PlanResult::physics_refusals, "lazy: kinematically allowed moves physics refused");
    v("contradictions", &PlanResult::contradictions, "lazy: the target, refused kinematically, allowed in physics");
    v("refused", &PlanResult::refused, "search: every refusal its oracle answered");
    v("explanation", &PlanResult::explanation, "a proven no: what closes the target off, what to move by hand");
    v("steps", &PlanResult::steps, "on a scene, when found: the objects after each step");
    v("seconds", &PlanResult::seconds, "wall time of the search or the training");
    v("limited", &PlanResult::limited, "cut by the time limit: partial");
    v("tree_dot", &PlanResult::tree_dot, "the search's questions (or the Q-Tree) as Graphviz DOT");
  }

  // The JSON of `qtree plan --json`.
  std::string ToJson() const;
  // What `qtree plan` prints.
  std::string ToText() const;
  // The robust line (each move's k / K) and the refusals in perturbed worlds; "" unless judged.
  std::string RobustText() const;
  // The perturbed worlds' seeds: "seed 1", "seeds 1-3".
  std::string WorldSeeds() const;
  Outcome outcome() const;
};

}  // namespace qtree::api
