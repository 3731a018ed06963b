// Exhaustive search of a scenario.
#include "taskplan/exact_solver.h"

#include <algorithm>
#include <functional>

namespace qtree::taskplan {

double TotalSequences(int n) {
  double total = 0.0, term = 1.0;
  for (int i = 1; i <= n; ++i) {
    term *= n - i + 1;  // n! / (n - i)!
    total += term;
  }
  return total;
}

ScenarioAnalysis AnalyzeExhaustive(FeasibilityOracle* oracle, int64_t limit) {
  ScenarioAnalysis a;
  const std::vector<std::string> obstacles = oracle->Obstacles();
  const std::string target = oracle->Target();
  a.total_sequences = TotalSequences(static_cast<int>(obstacles.size()));
  const int before = oracle->distinct_queries();
  std::vector<int64_t> by_level(obstacles.size() + 2, 0);
  Sequence prefix;
  std::vector<bool> used(obstacles.size(), false);
  std::function<void()> visit = [&] {
    if (a.feasible_count >= limit) {
      a.truncated = true;
      return;
    }
    if (oracle->Ask(prefix, target).feasible) {
      ++a.feasible_count;
      const int level = static_cast<int>(prefix.size()) + 1;
      ++by_level[level];
      if (!a.solvable || level < a.optimal_level) {
        a.solvable = true;
        a.optimal_level = level;
        a.optimal = prefix;
        a.optimal.push_back(target);
      }
    }
    for (size_t i = 0; i < obstacles.size(); ++i) {
      if (used[i] || !oracle->Ask(prefix, obstacles[i]).feasible) continue;
      used[i] = true;
      prefix.push_back(obstacles[i]);
      visit();
      prefix.pop_back();
      used[i] = false;
    }
  };
  visit();
  if (a.solvable) a.optimal_count = by_level[a.optimal_level];
  a.oracle_calls = oracle->distinct_queries() - before;
  return a;
}

}  // namespace qtree::taskplan
