// What the planning operations share: progress, the cache kept on an interrupt, the oracle,
// the certified search, the JSON pieces.
#include "api/plan_support.h"

#include <cstdio>
#include <exception>

#include "common/error.h"
#include "common/format.h"
#include "common/interrupt.h"

namespace qtree::api {

using nlohmann::ordered_json;

void Tell(const ProgressFn& progress, bool quiet, const Progress& event) {
  if (progress) {
    progress(event);
  } else if (!quiet) {
    std::fprintf(stderr, "%s\n", event.text.c_str());
  }
}

void Tell(const PlanOptions& options, const Progress& event) { Tell(options.progress, options.quiet, event); }

void Tell(const PlanOptions& options, const std::string& stage, const std::string& text) {
  Progress p;
  p.stage = stage;
  p.text = text;
  Tell(options, p);
}

void Warn(const PlanOptions& options, const std::string& stage, const std::string& text) {
  if (options.progress) {
    Tell(options, stage, text);
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
}

SaveCacheOnUnwind::SaveCacheOnUnwind(const taskplan::FeasibilityOracle* oracle, std::string path)
    : oracle_(oracle), path_(std::move(path)), exceptions_(std::uncaught_exceptions()) {}

SaveCacheOnUnwind::~SaveCacheOnUnwind() {
  if (path_.empty() || std::uncaught_exceptions() <= exceptions_) return;
  try {
    oracle_->SaveCache(path_);
    std::fprintf(stderr, "stopped: the oracle cache %s keeps the answers computed so far\n", path_.c_str());
  } catch (...) {
    // unwinding already: the first error is the one reported
  }
}

std::shared_ptr<taskplan::FeasibilityOracle> OracleOf(const Problem& problem, const PlanOptions& o) {
  std::shared_ptr<taskplan::FeasibilityOracle> oracle = problem.MakeOracle(o, o.cache.empty() ? 0.0 : kRecordFps);
  if (!o.cache.empty()) CheckOutputFolder(o.cache), oracle->LoadCache(o.cache);
  return oracle;
}

taskplan::QTreeOptions TrainingOptionsOf(const PlanOptions& a) {
  taskplan::QTreeOptions o;
  o.policy = taskplan::ParsePolicy(a.policy);
  o.seed = a.seed;
  o.max_episodes = a.max_episodes;
  o.beta = a.beta;
  o.steady_episodes = a.steady_episodes;
  o.steady_needs_no_new_node = a.steady_test != "qbar";
  o.update_order = a.update_order == "forward" ? taskplan::UpdateOrder::kForward : taskplan::UpdateOrder::kBackward;
  o.rnd_reading = a.rnd_reading == "walk" ? taskplan::RndReading::kWalk : taskplan::RndReading::kFrontier;
  return o;
}

Progress SearchRound(const taskplan::SearchProgress& s, double seconds, const char* calls) {
  Progress p;
  p.stage = "search";
  p.round = s.round;
  p.oracle_calls = s.oracle_calls;
  p.lower_bound = s.lower_bound;
  p.breadth_first = s.fallback;
  p.seconds = seconds;
  p.text = Format("  search: round %4d  %s %5d  %s %2d  %.2f s", s.round, calls, s.oracle_calls,
                  s.fallback ? "level (breadth-first)" : "lower bound", s.lower_bound, seconds);
  return p;
}

taskplan::SearchResult Certified(taskplan::FeasibilityOracle* oracle, const PlanOptions& o, bool show,
                                 bool count_optimal) {
  taskplan::SearchOptions options;
  options.lookahead = o.lookahead;
  options.count_optimal = count_optimal;
  const Stopwatch clock;
  taskplan::SearchResult r = taskplan::BlockerSearch(oracle, options, [&](const taskplan::SearchProgress& s) {
    if (show) Tell(o, SearchRound(s, clock.Seconds(), "oracle calls"));
  });
  if (show) {
    const double seconds = clock.Seconds();
    Progress p = Progress::Done(
        "search", seconds, Format("  search: done, %d oracle calls, %d rounds, %.2f s", r.oracle_calls, r.rounds, seconds),
        r.oracle_calls);
    p.round = r.rounds;
    Tell(o, p);
  }
  return r;
}

bool UsesLazyProof(const Problem& problem, const PlanOptions& options) {
  return problem.scene() != nullptr && !options.no_physics && options.proof == "lazy";
}

ordered_json CertificateJson(const taskplan::Certificate& c) {
  ordered_json j;
  j["proven"] = c.proven;
  j["method"] = c.method;
  j["assumptions"] = c.assumptions;
  j["assumptions_by_construction"] = c.assumptions_by_construction;
  j["lower_bound"] = c.lower_bound;
  j["violations"] = c.violations;
  j["stopped"] = c.stopped;
  return j;
}

ordered_json OptionalJson(const std::optional<bool>& b) { return b ? ordered_json(*b) : ordered_json(nullptr); }

ordered_json CountJson(long double x) {
  if (x < 9.2e18L) return static_cast<int64_t>(x);
  return static_cast<double>(x);
}

ordered_json CountJson(const std::optional<long double>& x) { return x ? CountJson(*x) : ordered_json(nullptr); }

}  // namespace qtree::api
