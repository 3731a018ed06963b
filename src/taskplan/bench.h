// Repeated trainings from scratch, per policy: the paper's Tables 1-3.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "taskplan/qtree.h"

namespace qtree::taskplan {

// One training of a benchmark.
struct BenchRun {
  Policy policy = Policy::kHeg;
  uint64_t seed = 0;
  TrainingResult result;
  bool optimal = false;            // the extracted sequence has the optimum's length
  bool proven = false;             // search: the planner proved its sequence optimal
  int first_optimal_episode = -1;  // 1st*
  double seconds = 0.0;            // wall time of the training
  bool finished = false;           // ran to its end (not cut by the time limit, not skipped)
};

// Mean and standard deviation of one figure over the runs of a policy.
struct Stat {
  double mean = 0.0;
  double std = 0.0;
  int count = 0;
};

// Summary of a policy's runs.
struct PolicySummary {
  Policy policy = Policy::kHeg;
  Stat episodes, oracle_calls, first_optimal;
  double optimal_share = 0.0;    // runs whose extracted sequence is optimal
  double converged_share = 0.0;  // runs that stopped at steady state
  double trainings_per_second = 0.0;
};

// Runs `runs` trainings per policy with seeds first_seed.. on `threads` threads (0 = all cores);
// Policy::kSearch runs the blocker-guided planner instead of a training. `make_oracle` gives
// each run a fresh oracle; results do not depend on `threads`. A run is optimal when its
// sequence reaches the target in `optimal_level` relocations. Once the time limit passes
// (SetTimeLimit), the runs not finished stay `finished = false` and the rest are skipped.
std::vector<BenchRun> RunBench(const std::function<std::unique_ptr<FeasibilityOracle>()>& make_oracle,
                               const std::vector<Policy>& policies, int runs,
                               const QTreeOptions& base, int optimal_level, int threads, uint64_t first_seed = 1);

// The runs of a CSV written by FormatCsv (what the table needs: policy, seed, episodes, MP
// calls, 1st*, optimal, converged, tree nodes, sequence); throws InputError naming the line.
std::vector<BenchRun> ParseCsv(const std::string& csv);

std::vector<PolicySummary> Summarize(const std::vector<BenchRun>& runs);

// The summary as the paper's table (text), and every run as CSV.
// With `published` (per policy: episodes, MP calls, 1st* of the paper's table), each such
// policy's row is followed by the paper's figures and our means' relative difference.
std::string FormatTable(const std::vector<PolicySummary>& summary,
                        const std::map<std::string, std::array<double, 3>>& published = {});
std::string FormatCsv(const std::vector<BenchRun>& runs);

}  // namespace qtree::taskplan
