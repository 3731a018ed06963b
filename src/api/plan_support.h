// What the planning operations (plan, analyze, compare, bench) share (not installed).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "api/options.h"
#include "api/analyze.h"
#include "api/plan.h"
#include "api/problem.h"
#include "api/util.h"
#include "common/interrupt.h"
#include "taskplan/blocker_search.h"
#include "taskplan/exact_solver.h"
#include "taskplan/qtree.h"

namespace qtree::api {

// The exhaustive search's default bound on feasible sequences.
inline constexpr int64_t kUnbounded = 10000000;

// Sends a progress event: to `progress` when set, else its text to stderr unless `quiet`.
void Tell(const ProgressFn& progress, bool quiet, const Progress& event);
// The same with options.progress and options.quiet.
void Tell(const PlanOptions& options, const Progress& event);
// The same for a line that carries no figures.
void Tell(const PlanOptions& options, const std::string& stage, const std::string& text);
// A warning: to options.progress when set, else to stderr even when quiet.
void Warn(const PlanOptions& options, const std::string& stage, const std::string& text);

// The event of one round of the blocker-guided search; `calls` names its questions in the line
// ("oracle calls", "kinematic calls").
Progress SearchRound(const taskplan::SearchProgress& s, double seconds, const char* calls);

// Saves an oracle's cache when the work ends by an exception (an interrupt, a refusal) before
// it saved it itself: the answers computed are kept.
class SaveCacheOnUnwind {
 public:
  SaveCacheOnUnwind(const taskplan::FeasibilityOracle* oracle, std::string path);
  ~SaveCacheOnUnwind();
  SaveCacheOnUnwind(const SaveCacheOnUnwind&) = delete;
  SaveCacheOnUnwind& operator=(const SaveCacheOnUnwind&) = delete;

 private:
  const taskplan::FeasibilityOracle* oracle_;
  std::string path_;
  int exceptions_;
};

// The time limit and the memory budget of a call, until it returns (or throws).
class Limits : public CallLimits {
 public:
  explicit Limits(const PlanOptions& o) : CallLimits(o.time_limit, o.memory_limit) {}
};

// The oracle of a run with its cache loaded (options.cache).
std::shared_ptr<taskplan::FeasibilityOracle> OracleOf(const Problem& problem, const PlanOptions& options);

// A training's options from a plan's.
taskplan::QTreeOptions TrainingOptionsOf(const PlanOptions& options);

// The blocker-guided planner on an oracle (options.lookahead; count_optimal as given), its
// rounds told when `show`.
taskplan::SearchResult Certified(taskplan::FeasibilityOracle* oracle, const PlanOptions& options, bool show,
                                 bool count_optimal = false);

// Whether Plan proves lazily: the search on a scene with physics and options.proof "lazy".
bool UsesLazyProof(const Problem& problem, const PlanOptions& options);

// Analysis of a set-dependent oracle: counts by sets, the optimum by the certified search.
AnalysisResult AnalyzeBySets(taskplan::FeasibilityOracle* oracle, const PlanOptions& options);
// Analysis of an oracle whose answers depend on the order: bounded enumeration.
AnalysisResult AnalyzeByEnumeration(taskplan::FeasibilityOracle* oracle, const PlanOptions& options,
                                    taskplan::AnalysisBatches batches = taskplan::AnalysisBatches::kPrefix);

// Refuses a tree picture that cannot be drawn (options.tree), before any work.
void CheckTreeOutput(const std::string& path);
// The Python that draws the plots (one with matplotlib), or "" when there is none.
std::string Plotter();
// Draws a bench's CSV with tools/plot_bench.py into `png`.
void PlotBench(const std::string& csv_text, const std::string& png, const std::string& title);

// JSON pieces the results share.
nlohmann::ordered_json CertificateJson(const taskplan::Certificate& c);
nlohmann::ordered_json OptionalJson(const std::optional<bool>& b);
// A plan's steps as JSON (where every object stood after each, the margins).
nlohmann::ordered_json StepsJson(const std::vector<PlanStep>& steps);
// A count as JSON: an integer while exact in 64 bits, else a float (null when none).
nlohmann::ordered_json CountJson(long double x);
nlohmann::ordered_json CountJson(const std::optional<long double>& x);

}  // namespace qtree::api
