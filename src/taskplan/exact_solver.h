// Exhaustive search of a scenario through its oracle: the optimum and the paper's difficulty.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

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
  bool truncated = false;        // stopped at the sequence limit or the time limit
  std::string stopped;           // the time limit's message when it stopped the search, or ""
  int oracle_calls = 0;          // distinct questions asked
  // Monotonicity broken: an object (or the target) feasible after a prefix and refused after a
  // longer one that starts with it (relocating more made it harder), counted once per longer
  // prefix and object; the first few as sentences.
  int64_t monotonicity_violations = 0;
  std::vector<std::string> violation_examples;

  double OptimalRatio() const { return optimal_count / total_sequences; }    // xi*/xi_t
  double FeasibleRatio() const { return feasible_count / total_sequences; }  // xi/xi_t
};

// Eq. 7: sum over i = 1..n of i! C(n, i).
double TotalSequences(int obstacles);

// Where an exhaustive search is, for progress reports.
struct AnalysisProgress {
  int oracle_calls = 0;         // distinct questions asked so far
  int64_t prefixes = 0;         // feasible prefixes visited
  int64_t feasible_count = 0;   // feasible sequences found
  int best_level = 0;           // shortest found so far (0: none yet)
};

// How an exhaustive analysis batches its questions (the answers, counts and examples are the
// same): a prefix's questions at a time; every feasible child's of a prefix at once (wider
// batches for threads, from states just reached); or level by level first.
enum class AnalysisBatches { kPrefix, kChildren, kLevel };

// Depth-first over every feasible prefix, asking the oracle for the target and each remaining
// obstacle. Stops after `limit` feasible sequences (truncated = true). `progress`, when given,
// is called after every question that reached the oracle (not its cache). At the time limit
// (SetTimeLimit) it returns what it found so far, truncated, with `stopped` set.
// With kLevel the same questions are asked first level by level, every feasible prefix of a
// length in one batch (wide batches for threads and workers; an oracle keeping whole physics
// states may have evicted a prefix's by the time its turn comes), then the depth-first pass
// reads them back. With kChildren, on entering a prefix the questions after each of its
// feasible children are asked in one batch, which the children then read back.
ScenarioAnalysis AnalyzeExhaustive(FeasibilityOracle* oracle, int64_t limit = 10000000,
                                   const std::function<void(const AnalysisProgress&)>& progress = {},
                                   AnalysisBatches batches = AnalysisBatches::kPrefix);

}  // namespace qtree::taskplan
