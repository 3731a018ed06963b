// The exhaustive analysis of a problem: the optimum, xi* and xi of xi_t (Eq. 7), by sets or by
// enumeration, physics asked only what the kinematic layer allows.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <memory>

#include "api/internal.h"
#include "api/analyze.h"
#include "api/plan.h"
#include "api/plan_support.h"
#include "api/util.h"
#include "common/format.h"
#include "common/interrupt.h"
#include "oracle/physics_oracle.h"
#include "taskplan/exact_solver.h"
#include "taskplan/gated_oracle.h"
#include "taskplan/lazy_search.h"
#include "taskplan/set_count.h"

namespace qtree::api {

using nlohmann::ordered_json;
using oracle::PhysicsOracle;

namespace {

// Exhaustive search (an oracle whose answers depend on the order), telling its progress at most
// once a second and at the end.
taskplan::ScenarioAnalysis Exhaustive(taskplan::FeasibilityOracle* oracle, int64_t limit, const PlanOptions& o,
                                      taskplan::AnalysisBatches batches) {
  if (!o.progress && o.quiet) return taskplan::AnalyzeExhaustive(oracle, limit, {}, batches);
  const Stopwatch clock;
  double printed = -1.0;
  const taskplan::ScenarioAnalysis x =
      taskplan::AnalyzeExhaustive(oracle, limit, [&](const taskplan::AnalysisProgress& a) {
        const double t = clock.Seconds();
        if (t - printed < 1.0) return;  // at most a line a second
        printed = t;
        Progress p;
        p.stage = "analyze";
        p.oracle_calls = a.oracle_calls;
        p.prefixes = a.prefixes;
        p.feasible_sequences = a.feasible_count;
        p.best_level = a.best_level;
        p.seconds = t;
        p.text = Format("  analyze: oracle calls %5d  prefixes %6lld  feasible sequences %6lld  best level %d  %.1f s",
                        a.oracle_calls, static_cast<long long>(a.prefixes), static_cast<long long>(a.feasible_count),
                        a.best_level, t);
        Tell(o, p);
      }, batches);
  const double seconds = clock.Seconds();
  Tell(o, Progress::Done("analyze", seconds, Format("  analyze: done, %d oracle calls, %.1f s", x.oracle_calls, seconds),
                         x.oracle_calls));
  return x;
}

// How the hand held what the feasible calls moved.
void TellGrip(const PlanOptions& o, const PhysicsOracle& physics) {
  int friction = 0, weld = 0;
  double slip = 0.0, turn = 0.0, placed = 0.0;
  for (const PhysicsOracle::CallRecord& c : physics.calls()) {
    if (!c.feasible || !c.grip.measured) continue;
    ++(c.grip.weld ? weld : friction);
    slip = std::max(slip, c.grip.slip);
    turn = std::max(turn, c.grip.tilt_deg);
    placed = std::max(placed, c.grip.placed_tilt_deg);
  }
  if (friction + weld == 0) return;
  Tell(o, "grip",
       Format("  grip: %d held by friction, %d by a weld; in the hand at most %.1f mm slip and %.1f deg turn; "
              "placed at most %.1f deg from upright",
              friction, weld, 1e3 * slip, turn, placed));
}

// Wall time per motion-layer call by how it ended (timings are not part of the deterministic
// answer), then the grip.
void TellCallTimes(const PlanOptions& o, const PhysicsOracle& physics) {
  std::map<std::string, std::vector<double>> by_outcome;
  for (const PhysicsOracle::CallRecord& c : physics.calls()) by_outcome[c.OutcomeName()].push_back(c.seconds);
  for (auto& [outcome, t] : by_outcome) {
    std::sort(t.begin(), t.end());
    const size_t m = t.size() / 2;
    const double median = t.size() % 2 == 1 ? t[m] : 0.5 * (t[m - 1] + t[m]);
    Tell(o, "calls", Format("  calls %-20s %4zu  median %7.3f s  max %7.3f s", outcome.c_str(), t.size(), median,
                            t.back()));
  }
  TellGrip(o, physics);
}

}  // namespace

AnalysisResult AnalyzeBySets(taskplan::FeasibilityOracle* oracle, const PlanOptions& o) {
  const Stopwatch clock;
  const taskplan::SetCount c = taskplan::CountBySets(*oracle);
  Tell(o, "analyze",
       Format("  analyze: counted by sets (%lld sets in the largest layer), %.2f s%s%s",
              static_cast<long long>(c.largest_layer), clock.Seconds(), c.complete ? "" : "; out of reach: ",
              c.why_not.c_str()));
  const taskplan::SearchResult best = Certified(oracle, PlanOptions{}, false);
  AnalysisResult r;
  r.method = "sets";
  r.solvable = best.found;
  r.optimal = best.sequence;
  r.optimal_level = static_cast<int>(best.sequence.size());
  r.xi_t = taskplan::TotalSequences(static_cast<int>(oracle->Obstacles().size()));
  if (c.complete) {
    r.optimal_sequences = c.optimal;
    r.feasible_sequences = c.feasible;
    r.oracle_calls = c.questions;
  }
  r.truncated = !c.complete;
  if (!c.complete) r.count_out_of_reach = c.why_not;
  r.certificate = best.certificate;
  return r;
}


AnalysisResult AnalyzeByEnumeration(taskplan::FeasibilityOracle* oracle, const PlanOptions& o,
                                    taskplan::AnalysisBatches batches) {
  const taskplan::ScenarioAnalysis x = Exhaustive(oracle, kUnbounded, o, batches);
  AnalysisResult r;
  r.method = "enumeration";
  // cut short before any sequence reached the target: not known
  if (x.solvable || !x.truncated) r.solvable = x.solvable;
  r.optimal = x.optimal;
  r.optimal_level = x.optimal_level;
  r.optimal_sequences = x.optimal_count;
  r.feasible_sequences = x.feasible_count;
  r.xi_t = x.total_sequences;
  r.oracle_calls = x.oracle_calls;
  r.truncated = x.truncated;
  r.stopped = x.stopped;
  r.monotonicity_violations = x.monotonicity_violations;
  r.violation_examples = x.violation_examples;
  return r;
}

AnalysisResult Analyze(const Problem& problem, const PlanOptions& options) {
  PlanOptions o = options;
  o.count_optimal = false;  // not an analysis option
  o.Validate();
  const Limits limits(o);
  std::shared_ptr<taskplan::FeasibilityOracle> oracle = OracleOf(problem, o);
  const SaveCacheOnUnwind keep(oracle.get(), o.cache);
  const bool physics = problem.scene() != nullptr && !o.no_physics;
  // auto: by levels on the kinematic layer; with physics, whose whole states a level would
  // evict, a prefix's children at once
  using Batches = taskplan::AnalysisBatches;
  const Batches batches = o.analysis_batches == "level"                    ? Batches::kLevel
                          : o.analysis_batches == "prefix"                 ? Batches::kPrefix
                          : o.analysis_batches == "children" || physics    ? Batches::kChildren
                                                                           : Batches::kLevel;
  // with physics and the lazy proof, physics is asked only what the kinematic layer allows
  std::shared_ptr<taskplan::FeasibilityOracle> kinematic;
  std::unique_ptr<taskplan::GatedOracle> gated;
  if (physics && o.proof == "lazy") {
    PlanOptions k = o;
    k.no_physics = true;
    kinematic = problem.MakeOracle(k);
    gated = std::make_unique<taskplan::GatedOracle>(kinematic.get(), oracle.get());
  }
  taskplan::FeasibilityOracle* asked = gated ? gated.get() : oracle.get();
  AnalysisResult r = asked->SetDependent() ? AnalyzeBySets(asked, o)
                                           : AnalyzeByEnumeration(asked, o, batches);
  r.source = problem.source();
  r.oracle = problem.Kind(o);
  r.obstacles = oracle->Obstacles().size();
  // a physics oracle without the gate (--proof physics, or one of the user's, such as Dask's)
  // was asked every question
  r.proof = gated ? "lazy" : r.oracle == "physics" ? "physics" : "";
  if (gated) {
    r.kinematic_refusals = gated->cheap_refusals();
    r.physics_questions = gated->expensive_asked();
    r.kinematic_unreached = gated->cheap_unreached();
  }
  if (!o.cache.empty()) oracle->SaveCache(o.cache);
  r.worst_margins = MarginFiguresOf(WorstHeldMargins(*oracle));  // none measured on the kinematic layer
  if (const auto* p = dynamic_cast<const PhysicsOracle*>(oracle.get())) r.adjudicated = p->adjudicated();
  if (const auto* p = dynamic_cast<const PhysicsOracle*>(oracle.get())) TellCallTimes(o, *p);
  r.limited = CallLimitPassed();
  if (r.limited && r.stopped.empty() && r.certificate) r.stopped = r.certificate->stopped;
  return r;
}

nlohmann::ordered_json AnalysisResult::RatioJson(const std::optional<long double>& count) const {
  if (!count) return nullptr;
  // enumeration counts in 64 bits, the sets in long double: each divided as it was counted
  if (method == "enumeration") return static_cast<double>(static_cast<int64_t>(*count)) / xi_t;
  return static_cast<double>(*count / xi_t);
}

std::string AnalysisResult::ToJson() const {
  ordered_json j;
  j["source"] = source;
  j["obstacles"] = obstacles;
  j["method"] = method;
  j["oracle"] = oracle;
  j["solvable"] = OptionalJson(solvable);
  j["optimal"] = optimal;
  j["optimal_level"] = optimal_level;
  j["optimal_sequences"] = CountJson(optimal_sequences);
  j["feasible_sequences"] = CountJson(feasible_sequences);
  j["xi_t"] = xi_t;
  j["xi_opt_over_xi_t"] = RatioJson(optimal_sequences);
  j["xi_over_xi_t"] = RatioJson(feasible_sequences);
  j["oracle_calls"] = CountJson(oracle_calls);
  j["truncated"] = truncated;
  if (!count_out_of_reach.empty()) j["count_out_of_reach"] = count_out_of_reach;
  if (method == "enumeration" && !stopped.empty()) j["stopped"] = stopped;
  if (certificate) j["certificate"] = CertificateJson(*certificate);
  if (method == "sets" && limited) j["stopped"] = stopped;
  if (monotonicity_violations) {
    j["monotonicity_violations"] = *monotonicity_violations;
    j["violation_examples"] = violation_examples;
  }
  if (!proof.empty()) {
    j["proof"] = proof;
    if (proof == "lazy") {
      j["physics_questions"] = physics_questions;
      j["kinematic_refusals"] = kinematic_refusals;
      j["kinematic_unreached"] = kinematic_unreached;
      j["assumptions"] = {taskplan::kRelaxationAssumption};
    }
  }
  if (!worst_margins.empty()) j["worst_margins"] = MarginsJson(worst_margins);
  if (adjudicated > 0) j["adjudicated"] = adjudicated;
  return j.dump(2);
}

std::string AnalysisResult::ToText() const {
  const std::string seq = Joined(optimal, " -> ");
  const std::string such = !optimal_sequences ? std::string("how many such: out of reach")
                                              : CountJson(optimal_sequences).dump() + " such";
  std::string t;
  if (!stopped.empty() || (limited && method == "sets")) t += "stopped: " + stopped + "\n";
  t += Format("%s: %s (level %d, %s%s)\n", truncated ? "shortest found" : "optimum",
              seq.empty() ? (truncated ? "none yet" : "none") : seq.c_str(), optimal_level,
              truncated && optimal_sequences ? "at least " : "", such.c_str());
  if (!feasible_sequences) {
    t += Format("feasible sequences: out of reach (%s) of xi_t = %.6g\n", count_out_of_reach.c_str(), xi_t);
  } else {
    t += Format("feasible sequences xi = %s%s of xi_t = %.6g; xi*/xi_t = %.3g%%, xi/xi_t = %.3g%%\n",
                truncated ? "at least " : "", CountJson(feasible_sequences).dump().c_str(), xi_t,
                100.0 * RatioJson(optimal_sequences).get<double>(), 100.0 * RatioJson(feasible_sequences).get<double>());
  }
  if (monotonicity_violations) {
    t += Format("monotonicity violations: %lld%s\n", static_cast<long long>(*monotonicity_violations),
                violation_examples.empty() ? "" : (" (e.g. " + violation_examples.front() + ")").c_str());
  }
  if (proof == "lazy") {
    t += Format("physics asked %d questions, %d refused on the kinematic layer (the lazy proof: assuming %s)\n",
                physics_questions, kinematic_refusals, taskplan::kRelaxationAssumption);
  } else if (proof == "physics") {
    t += "every question asked of physics\n";
  }
  return t;
}

Outcome AnalysisResult::outcome() const {
  if (limited) return Outcome::kLimitReached;
  return solvable == true ? Outcome::kFound : Outcome::kNotFound;
}

}  // namespace qtree::api
