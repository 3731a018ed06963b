// Measuring the relaxation the lazy proof assumes: two oracles asked the same questions, their
// disagreements by kind.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "taskplan/oracle.h"

namespace qtree::taskplan {

// One question the two oracles answered differently.
struct Disagreement {
  Sequence prefix;
  std::string object;
  Answer cheap, expensive;
};

// What the comparison found.
struct Comparison {
  int questions = 0;           // the cheap oracle's exhaustive analysis asked these
  int compared = 0;            // of them, those whose prefix the expensive oracle reached too
  int prefix_unreached = 0;    // skipped: the expensive oracle refused a step of their prefix
  int agree = 0;
  std::vector<Disagreement> cheap_yes_expensive_no;  // harmless to the lazy proof
  std::vector<Disagreement> cheap_no_expensive_yes;  // breaks it
  bool truncated = false;      // the cheap analysis stopped at its bound or the time limit
};

// How far a comparison has got: the cheap analysis's questions so far (while it runs), then
// those asked of the expensive oracle too.
struct CompareProgress {
  bool cheap_done = false;
  int questions = 0;
  int compared = 0;
  int agree = 0;
};

// Runs the exhaustive analysis on `cheap`, then asks `expensive` every question it asked whose
// prefix `expensive` also reaches (shorter prefixes first, each prefix's questions as one
// batch) and sorts the answers by agreement. Moves behind a prefix only the expensive oracle
// allows are not seen: the first disagreement on the way to them is. `progress`, when given, is
// called after each question of the cheap analysis and each batch asked of the expensive one.
Comparison CompareOracles(FeasibilityOracle* cheap, FeasibilityOracle* expensive, int64_t limit = 10000000,
                          const std::function<void(const CompareProgress&)>& progress = {});

}  // namespace qtree::taskplan
