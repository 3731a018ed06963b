// Counting a scenario's feasible sequences by dynamic programming over sets of relocated
// objects, for oracles whose answers depend only on that set (the paper's xi and xi*).
#pragma once

#include <cstdint>
#include <string>

#include "taskplan/oracle.h"

namespace qtree::taskplan {

// What the count found; figures are exact when `complete`.
struct SetCount {
  bool complete = false;      // false: out of reach (see `why_not`); the figures are partial
  std::string why_not;
  long double feasible = 0;   // xi: feasible sequences ending with the target
  long double optimal = 0;    // xi*: those of the shortest length
  int optimal_level = 0;      // their length with the target; 0 when there is none
  long double questions = 0;  // questions an exhaustive depth-first search would ask
  int64_t largest_layer = 0;  // the most sets of one size that were held at once
};

// Sets of k relocated objects reachable by a feasible sequence, k = 0, 1, ..., each with the
// number of sequences reaching it; only two layers are held at once. Stops, incomplete, when a
// layer would exceed `max_states` sets. Needs oracle.SetDependent() and at most 63 obstacles
// (incomplete otherwise). The oracle's counters are untouched.
SetCount CountBySets(const FeasibilityOracle& oracle, int64_t max_states = 4000000);

}  // namespace qtree::taskplan
