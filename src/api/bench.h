// Benches of repeated trainings (the paper's Tables 1-3) and synthetic problems.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "api/options.h"
#include "api/plan.h"
#include "api/problem.h"
#include "taskplan/bench.h"

namespace qtree::api {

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
