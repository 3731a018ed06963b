// Counting feasible sequences over sets.
#include "taskplan/set_count.h"

#include <unordered_map>

namespace qtree::taskplan {

SetCount CountBySets(const FeasibilityOracle& oracle, int64_t max_states) {
  SetCount c;
  const int n = static_cast<int>(oracle.Obstacles().size());
  if (!oracle.SetDependent()) {
    c.why_not = "the oracle's answers depend on the order of relocations";
    return c;
  }
  if (n > 63) {
    c.why_not = "more than 63 obstacles";
    return c;
  }
  ObjectSet scratch(n + 1);
  auto feasible = [&](uint64_t set, int object) {
    scratch.SetFirstWord(set);
    return oracle.FeasibleForSet(scratch, object);
  };
  std::unordered_map<uint64_t, long double> layer = {{0, 1.0L}};
  for (int k = 0; !layer.empty(); ++k) {
    c.largest_layer = std::max<int64_t>(c.largest_layer, static_cast<int64_t>(layer.size()));
    std::unordered_map<uint64_t, long double> next;
    long double reach_target = 0;
    for (const auto& [set, ways] : layer) {
      c.questions += ways * (1 + n - k);  // the target, then every remaining obstacle
      if (feasible(set, n)) reach_target += ways;
      for (int x = 0; x < n; ++x) {
        const uint64_t bit = uint64_t{1} << x;
        if ((set & bit) != 0 || !feasible(set, x)) continue;
        next[set | bit] += ways;
        if (static_cast<int64_t>(next.size()) > max_states) {
          c.why_not = "more than " + std::to_string(max_states) + " sets of " + std::to_string(k + 1) +
                      " relocated objects";
          return c;
        }
      }
    }
    if (reach_target > 0 && c.optimal_level == 0) {
      c.optimal_level = k + 1;
      c.optimal = reach_target;
    }
    c.feasible += reach_target;
    layer = std::move(next);
  }
  c.complete = true;
  return c;
}

}  // namespace qtree::taskplan
