// Random synthetic problems with a unique optimum at a chosen level and many routes: layered
// clutter (some objects free, the rest blocked by one or two alternative sets of others).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "taskplan/oracle.h"
#include "taskplan/synthetic_oracle.h"

namespace qtree::taskplan {

// A synthetic problem as the YAML format holds it.
struct SyntheticProblem {
  std::string target = "T";
  std::vector<std::string> objects;                                      // O1 .. ON
  std::map<std::string, std::vector<std::vector<std::string>>> access;   // unlisted: never
  Sequence optimum;  // the unique shortest sequence, target last
  int tries = 0;     // random draws until one had that optimum
};

// A problem of `objects` obstacles whose unique optimum has `level` relocations (the target's
// included). Deterministic in `seed`. Throws InputError when objects is not 1..500 or level
// not 2..min(objects + 1, 60), or when no draw of 10000 qualifies.
SyntheticProblem GenerateSynthetic(int objects, int level, uint64_t seed);

// The problem as a synthetic oracle (content hash "generated").
SyntheticOracle OracleOf(const SyntheticProblem& problem);

// The problem as a synthetic oracle file, with `comment` lines at the top.
std::string SyntheticToYaml(const SyntheticProblem& problem, const std::string& comment);

}  // namespace qtree::taskplan
