// Planning on a problem: a plan by any policy with its certificate (the result is in
// plan_result.h, the analysis in analyze.h, benches and synthetic problems in bench.h).
#pragma once

#include "api/options.h"
#include "api/plan_result.h"
#include "api/problem.h"

namespace qtree::api {

// Plans on the problem with options.policy: a Q-Tree training followed by the certifying
// search (for the optimality flag and 1st*), or the blocker-guided search alone. Loads and
// saves options.cache; progress to options.progress, else on stderr unless options.quiet.
// Throws InputError on bad options, Interrupted on Ctrl-C (the cache kept).
PlanResult Plan(const Problem& problem, const PlanOptions& options);

}  // namespace qtree::api
