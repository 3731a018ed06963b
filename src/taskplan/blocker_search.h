// The blocker-guided planner: reasons backward from the target over the blockers that
// refusals return, verifies the shortest sequence they allow with the oracle, and certifies
// its optimum; falls back to a breadth-first search by level when an answer breaks the
// assumptions that certificate rests on.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "taskplan/oracle.h"

namespace qtree::taskplan {

// Options of the blocker-guided planner.
struct SearchOptions {
  int max_calls = 100000;         // distinct questions the planner may ask
  int64_t max_states = 2000000;   // states of one offline search over what is known
  // Also ask, in the same batch as the next verification, the plan's objects that were never
  // asked (at the verified prefix): more questions at once, fewer rounds.
  bool lookahead = false;
  // On an oracle that does not guarantee the assumptions (the motion layer), prove the found
  // sequence's level again by breadth-first search over real prefixes, which needs no
  // monotonicity (only sound blockers, for pruning): more questions, a weaker assumption.
  bool check_bound = true;
  // Also count the optimum's sequences (SearchResult::optimal_count): the target is asked
  // after every feasible prefix one shorter than the optimum (pruned only by sound blockers);
  // runs the breadth-first re-proof on any oracle.
  bool count_optimal = false;

  // Throws InputError naming the first bad field.
  void Validate() const;
};

// Why the planner's answer is (or is not) the optimum.
struct Certificate {
  bool proven = false;   // no feasible sequence is shorter (under `assumptions`)
  std::string method;    // "blocker_bound", "level_bfs"; "" when not proven
  // What the proof assumes of the oracle: "monotone", "sound_blockers"; empty: nothing.
  std::vector<std::string> assumptions;
  bool assumptions_by_construction = false;  // the oracle guarantees them (synthetic)
  int lower_bound = 0;   // proven lower bound on the optimum's level (0: none)
  std::vector<std::string> violations;  // answers that contradicted an assumption
  std::string stopped;   // the budget that ended the search early, or ""
};

// One progress report, after each round of questions.
struct SearchProgress {
  int round = 0;
  int oracle_calls = 0;
  int lower_bound = 0;    // level of the shortest sequence still allowed
  bool fallback = false;  // in the breadth-first fallback
};

// What the planner found.
struct SearchResult {
  Sequence sequence;         // target last; every step answered feasible after its prefix
  bool found = false;
  bool no_solution = false;  // proven (see the certificate): no sequence reaches the target
  Certificate certificate;
  int oracle_calls = 0;      // distinct questions asked (the paper's MP_call)
  int rounds = 0;            // batches of questions
  int named_objects = 0;     // distinct objects that the blockers of the answers named
  // With SearchOptions::count_optimal and a proven optimum: the feasible sequences of its
  // level (xi*, assuming sound blockers); 0 when not counted.
  int64_t optimal_count = 0;
};

// Plans on `oracle` (not owned); deterministic: the same answers give the same questions.
SearchResult BlockerSearch(FeasibilityOracle* oracle, const SearchOptions& options,
                           const std::function<void(const SearchProgress&)>& progress = {});

}  // namespace qtree::taskplan
