// Exhaustive search of a scenario through its oracle: the optimum and the paper's difficulty.
#pragma once

#include <cstdint>

#include "taskplan/oracle.h"

namespace qtree::taskplan {

// The structure of a scenario as exhaustive search finds it.
struct ScenarioAnalysis {
  bool solvable = false;
  Sequence optimal;              // a shortest feasible sequence, target last (first found)
  int optimal_level = 0;         // its tree level (length including the target)
  int64_t optimal_count = 0;     // xi*: feasible sequences of that length
  int64_t feasible_count = 0;    // xi: every feasible sequence ending with the target
  double total_sequences = 0.0;  // xi_t, Eq. 7
  bool truncated = false;        // stopped at the sequence limit
  int oracle_calls = 0;          // distinct questions asked

  double OptimalRatio() const { return optimal_count / total_sequences; }    // xi*/xi_t
  double FeasibleRatio() const { return feasible_count / total_sequences; }  // xi/xi_t
};

// Eq. 7: sum over i = 1..n of i! C(n, i).
double TotalSequences(int obstacles);

// Depth-first over every feasible prefix, asking the oracle for the target and each remaining
// obstacle. Stops after `limit` feasible sequences (truncated = true).
ScenarioAnalysis AnalyzeExhaustive(FeasibilityOracle* oracle, int64_t limit = 10000000);

}  // namespace qtree::taskplan
