// The planning commands.
#include "cli/plan_commands.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <map>
#include <exception>
#include <memory>

#include "cli/cli_util.h"
#include "scene/mjcf_composer.h"
#include "common/error.h"
#include "common/interrupt.h"
#include "common/json_position.h"
#include "scene/scene_loader.h"
#include "taskplan/bench.h"
#include "taskplan/exact_solver.h"
#include "taskplan/qtree.h"
#include "taskplan/set_count.h"
#include "taskplan/synthetic_generator.h"
#include "taskplan/synthetic_oracle.h"

namespace qtree::cli {

namespace fs = std::filesystem;

namespace {

using nlohmann::ordered_json;

// Forwards to another oracle (shared by the trainings of a bench on one physics scene).
class ForwardingOracle : public taskplan::FeasibilityOracle {
 public:
  explicit ForwardingOracle(taskplan::FeasibilityOracle* inner) : inner_(inner) {}
  std::vector<std::string> Obstacles() const override { return inner_->Obstacles(); }
  std::string Target() const override { return inner_->Target(); }
  std::string ContentHash() const override { return inner_->ContentHash(); }

 protected:
  taskplan::Answer DoAsk(const taskplan::Sequence& s, const std::string& o) override {
    return inner_->Ask(s, o);
  }
  std::vector<taskplan::Answer> DoAskMany(const std::vector<taskplan::Question>& q) override {
    return inner_->AskMany(q);
  }

 private:
  taskplan::FeasibilityOracle* inner_;
};

// The oracle of a plan: synthetic, or the motion layer on a scene.
// Saves an oracle's cache when the work ends by an exception (an interrupt, a refusal) before
// it saved it itself: the answers computed are kept.
class SaveCacheOnUnwind {
 public:
  SaveCacheOnUnwind(const taskplan::FeasibilityOracle* oracle, std::string path)
      : oracle_(oracle), path_(std::move(path)), exceptions_(std::uncaught_exceptions()) {}
  ~SaveCacheOnUnwind() {
    if (path_.empty() || std::uncaught_exceptions() <= exceptions_) return;
    try {
      oracle_->SaveCache(path_);
      std::fprintf(stderr, "stopped: the oracle cache %s keeps the answers computed so far\n", path_.c_str());
    } catch (...) {
      // unwinding already: the first error is the one reported
    }
  }
  SaveCacheOnUnwind(const SaveCacheOnUnwind&) = delete;
  SaveCacheOnUnwind& operator=(const SaveCacheOnUnwind&) = delete;

 private:
  const taskplan::FeasibilityOracle* oracle_;
  std::string path_;
  int exceptions_;
};

// The time and memory limits of a plan, analyze or bench run, from now on.
void ApplyLimits(const PlanArgs& a) {
  if (!(a.time_limit >= 0.0 && a.time_limit <= 1e7)) throw InputError("--time-limit: expected 0 (none) to 1e7 s");
  if (!(a.memory_limit == 0.0 || (a.memory_limit >= 1.0 && a.memory_limit <= 1e7))) {
    throw InputError("--memory-limit: expected 0 (none) or 1 to 1e7 MB");
  }
  if (!SetMemoryLimit(a.memory_limit)) {
    throw InputError("--memory-limit: the system refused a limit of " + std::to_string(a.memory_limit) + " MB");
  }
  SetTimeLimit(a.time_limit);
}

std::unique_ptr<taskplan::FeasibilityOracle> MakeOracle(const PlanArgs& a) {
  if (a.threads < 1 || a.threads > 64) throw InputError("--threads: expected 1 to 64");
  if (!a.synthetic.empty()) {
    return std::make_unique<taskplan::SyntheticOracle>(taskplan::SyntheticOracle::FromFile(a.synthetic));
  }
  if (a.scene.empty()) throw InputError("give a SCENE or --synthetic FILE");
  motion::RelocationOptions options = RelocationOptionsOf(a.no_physics);
  // with a cache, the moves' frames go into it too, at render's default rate (render --cache
  // draws them without simulating again)
  if (!a.cache.empty() && !a.no_physics) options.record_fps = kRecordFps;
  return std::make_unique<PhysicsOracle>(scene::LoadScene(a.scene), options, a.threads);
}

taskplan::QTreeOptions OptionsOf(const PlanArgs& a) {
  taskplan::QTreeOptions o;
  o.policy = taskplan::ParsePolicy(a.policy);
  o.seed = a.seed;
  o.max_episodes = a.max_episodes;
  o.beta = a.beta;
  o.steady_episodes = a.steady_episodes;
  if (o.policy != taskplan::Policy::kSearch) o.Validate();
  return o;
}

// One progress line of a training on stderr.
void PrintProgress(const taskplan::Progress& p, double seconds) {
  std::fprintf(stderr, "  episode %5d  oracle calls %5d  eps %.4f  Qbar %10.3f  %.2f s\n", p.episode,
               p.oracle_calls, p.epsilon, p.qbar, seconds);
}

// The exhaustive search's default bound on feasible sequences.
constexpr int64_t kUnbounded = 10000000;

// Exhaustive search (an oracle whose answers depend on the order); with `show`, a progress line
// on stderr at most every second and one at the end.
taskplan::ScenarioAnalysis Exhaustive(taskplan::FeasibilityOracle* oracle, int64_t limit, bool show) {
  if (!show) return taskplan::AnalyzeExhaustive(oracle, limit);
  const Stopwatch clock;
  double printed = -1.0;
  const taskplan::ScenarioAnalysis x =
      taskplan::AnalyzeExhaustive(oracle, limit, [&](const taskplan::AnalysisProgress& p) {
        const double t = clock.Seconds();
        if (t - printed < 1.0) return;  // at most a line a second
        printed = t;
        std::fprintf(stderr, "  analyze: oracle calls %5d  prefixes %6lld  feasible sequences %6lld  best level %d  %.1f s\n",
                     p.oracle_calls, static_cast<long long>(p.prefixes), static_cast<long long>(p.feasible_count),
                     p.best_level, t);
      });
  std::fprintf(stderr, "  analyze: done, %d oracle calls, %.1f s\n", x.oracle_calls, clock.Seconds());
  return x;
}

// A count as JSON: an integer while exact in 64 bits, else a float.
ordered_json CountJson(long double x) {
  if (x < 9.2e18L) return static_cast<int64_t>(x);
  return static_cast<double>(x);
}

// Whether a sequence of this length is optimal by the certificate: true, false, or null when
// the certificate does not say.
ordered_json OptimalFlag(bool found, size_t length, const taskplan::SearchResult& best) {
  if (!found) return false;
  if (!best.certificate.proven || !best.found) return nullptr;
  if (length < best.sequence.size()) return nullptr;  // a shorter sequence: the proof was wrong
  return length == best.sequence.size();
}

// What every plan's output shares: where each object stood after each step (on a scene), the
// timing, the --out file and --json on stdout. True when it printed the JSON (no text wanted).
bool Emit(const PlanArgs& a, taskplan::FeasibilityOracle* oracle, const taskplan::Sequence& sequence, bool found,
          ordered_json timing, ordered_json* j) {
  if (auto* physics = dynamic_cast<PhysicsOracle*>(oracle); physics != nullptr && found) {
    (*j)["scene"] = a.scene;
    (*j)["steps"] = StepsOf(physics, sequence);
  }
  (*j)["timing"] = std::move(timing);
  if (!a.out.empty()) WriteText(a.out, j->dump(2) + "\n");
  if (a.json) std::cout << j->dump(2) << "\n";
  return a.json;
}

// Where a cache file holds the answer to (prefix, object): its "feasible" value (line 1 when
// the file no longer says).
TextPosition PlaceOfCachedAnswer(const std::string& cache, const taskplan::Sequence& prefix, const std::string& object) {
  const std::string text = ReadFile(cache);
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    const nlohmann::json& answers = j.at("answers");
    for (size_t i = 0; i < answers.size(); ++i) {
      if (answers[i].at("sequence") == prefix && answers[i].at("object") == object) {
        const TextPosition p = PositionOfPointer(text, "/answers/" + std::to_string(i) + "/feasible");
        if (p.line > 0) return p;
      }
    }
  } catch (const std::exception&) {
  }
  return {1, 1};
}

// With a cache, the sequence about to be reported is asked again of a fresh oracle (no cache)
// on a synthetic problem (a scene's plan is replayed in physics by StepsOf anyway): an edited or
// stale cache cannot make a wrong plan look right.
void CheckWithoutCache(const PlanArgs& a, const taskplan::Sequence& sequence) {
  if (a.cache.empty() || a.synthetic.empty() || sequence.empty()) return;
  std::unique_ptr<taskplan::FeasibilityOracle> live = MakeOracle(a);
  for (size_t k = 0; k < sequence.size(); ++k) {
    const taskplan::Sequence prefix(sequence.begin(), sequence.begin() + k);
    if (!live->Ask(prefix, sequence[k]).feasible) {
      const TextPosition at = PlaceOfCachedAnswer(a.cache, prefix, sequence[k]);
      throw InputError({InputProblem{a.cache, at.line, at.column,
                                     "its answers contradict the oracle (" + sequence[k] + " after " +
                                         (prefix.empty() ? std::string("nothing") : Joined(prefix, ", ")) +
                                         " is refused): the cache is stale or was edited; remove it"}});
    }
  }
}

// The exit code of a plan: 3 when the time limit cut it (after a message; the partial result
// was printed), else 0 or 1 by whether it reaches the target.
int LimitedExit(bool limited, bool found) {
  if (limited) {
    std::fprintf(stderr, "qtree: the time limit was reached: the result above is partial\n");
    return static_cast<int>(ExitCode::kLimitReached);
  }
  return static_cast<int>(found ? ExitCode::kOk : ExitCode::kNoSolution);
}

// The plan of the blocker-guided planner as JSON and text.
int PlanBySearch(const PlanArgs& a, taskplan::FeasibilityOracle* oracle) {
  const Stopwatch clock;
  const taskplan::SearchResult r = Certified(oracle, a.lookahead, !a.quiet, a.count_optimal);
  const double seconds = clock.Seconds();
  const bool limited = TimeLimitPassed();
  CheckWithoutCache(a, r.sequence);
  if (!a.cache.empty()) oracle->SaveCache(a.cache);
  ordered_json j;
  j["source"] = a.synthetic.empty() ? a.scene : a.synthetic;
  j["policy"] = "search";
  j["sequence"] = r.sequence;
  j["found"] = r.found;
  j["optimal"] = r.found && r.certificate.proven ? ordered_json(true) : ordered_json(nullptr);
  j["no_solution"] = r.no_solution;
  j["certificate"] = CertificateJson(r.certificate);
  j["oracle_calls"] = r.oracle_calls;
  j["rounds"] = r.rounds;
  j["named_objects"] = r.named_objects;
  if (a.count_optimal) {
    j["optimal_sequences"] = r.optimal_count > 0 ? ordered_json(r.optimal_count) : ordered_json(nullptr);
  }
  if (!Emit(a, oracle, r.sequence, r.found && !limited, {{"search_seconds", seconds}}, &j)) {
    const std::string seq = Joined(r.sequence, " -> ");
    const char* verdict = !r.found ? (r.no_solution ? "  (no sequence reaches the target)" : "  (not found)")
                          : r.certificate.proven ? "  (optimal, proven)"
                                                 : "  (optimality not proven)";
    std::printf("sequence: %s%s\n", seq.empty() ? "(none)" : seq.c_str(), verdict);
    std::printf("oracle calls %d in %d rounds, proof: %s%s%s, %.3f s\n", r.oracle_calls, r.rounds,
                r.certificate.proven ? r.certificate.method.c_str() : "none",
                r.certificate.assumptions.empty() ? "" : " assuming ",
                Joined(r.certificate.assumptions, " and ").c_str(), seconds);
    if (a.count_optimal && r.optimal_count > 0) {
      std::printf("optimal sequences: %lld (every feasible prefix one shorter asked for the target)\n",
                  static_cast<long long>(r.optimal_count));
    }
    for (const std::string& v : r.certificate.violations) std::printf("  assumption broken: %s\n", v.c_str());
    if (!r.certificate.stopped.empty()) std::printf("  stopped: %s\n", r.certificate.stopped.c_str());
  }
  return LimitedExit(limited, r.found);
}

}  // namespace

motion::RelocationOptions RelocationOptionsOf(bool no_physics) {
  motion::RelocationOptions o;
  o.physics = !no_physics;
  return o;
}

taskplan::SearchResult Certified(taskplan::FeasibilityOracle* oracle, bool lookahead, bool show,
                                 bool count_optimal) {
  taskplan::SearchOptions options;
  options.lookahead = lookahead;
  options.count_optimal = count_optimal;
  const Stopwatch clock;
  taskplan::SearchResult r = taskplan::BlockerSearch(oracle, options, [&](const taskplan::SearchProgress& p) {
    if (show) {
      std::fprintf(stderr, "  search: round %4d  oracle calls %5d  %s %2d  %.2f s\n", p.round, p.oracle_calls,
                   p.fallback ? "level (breadth-first)" : "lower bound", p.lower_bound, clock.Seconds());
    }
  });
  if (show) {
    std::fprintf(stderr, "  search: done, %d oracle calls, %d rounds, %.2f s\n", r.oracle_calls, r.rounds,
                 clock.Seconds());
  }
  return r;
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

ordered_json StepsOf(PhysicsOracle* oracle, const taskplan::Sequence& sequence) {
  ordered_json steps = ordered_json::array();
  for (size_t k = 1; k <= sequence.size(); ++k) {
    std::string why;
    if (!oracle->ShowStateAfter(taskplan::Sequence(sequence.begin(), sequence.begin() + k), &why)) {
      throw InputError("the planned sequence does not replay in physics (" + why +
                       "); with --cache, the cache is stale or was edited: remove it");
    }
    ordered_json positions;
    for (const auto& [name, p] : motion::ObjectPositions(oracle->world(), oracle->scene())) {
      positions[name] = {std::round(p[0] * 1e6) / 1e6, std::round(p[1] * 1e6) / 1e6,
                         std::round(p[2] * 1e6) / 1e6};
    }
    steps.push_back({{"object", sequence[k - 1]}, {"positions", positions}});
  }
  return steps;
}

int Plan(const PlanArgs& a) {
  ApplyLimits(a);
  const taskplan::QTreeOptions options = OptionsOf(a);
  if (a.count_optimal && options.policy != taskplan::Policy::kSearch) {
    throw InputError("--count-optimal: only with --policy search");
  }
  std::unique_ptr<taskplan::FeasibilityOracle> oracle = MakeOracle(a);
  if (!a.cache.empty()) CheckOutputFolder(a.cache), oracle->LoadCache(a.cache);
  const SaveCacheOnUnwind keep(oracle.get(), a.cache);
  if (!a.out.empty()) CheckOutputFolder(a.out);
  if (options.policy == taskplan::Policy::kSearch) {
    std::fprintf(stderr, "plan: blocker-guided search\n");
    return PlanBySearch(a, oracle.get());
  }
  std::fprintf(stderr, "plan: policy %s, seed %llu, Ep_max %d, beta %g\n", a.policy.c_str(),
               static_cast<unsigned long long>(a.seed), options.max_episodes, options.beta);
  const Stopwatch clock;
  taskplan::QTree tree(oracle.get(), options);
  const taskplan::TrainingResult r = tree.Train([&](const taskplan::Progress& p) {
    if (!a.quiet) PrintProgress(p, clock.Seconds());
  });
  const double train_seconds = clock.Seconds();
  const bool limited = TimeLimitPassed();  // a partial result: the tree as the limit left it
  // the certified optimum, for 1st* and the optimality flag: on the same oracle after training,
  // so that the training's call count stays its own and its answers are reused
  const taskplan::SearchResult best = Certified(oracle.get(), a.lookahead, !a.quiet);
  CheckWithoutCache(a, r.sequence);
  CheckWithoutCache(a, best.sequence);
  if (!a.cache.empty()) oracle->SaveCache(a.cache);
  const bool proven = best.certificate.proven && best.found;
  ordered_json j;
  j["source"] = a.synthetic.empty() ? a.scene : a.synthetic;
  j["policy"] = a.policy;
  j["seed"] = a.seed;
  j["sequence"] = r.sequence;
  j["found"] = r.found;
  j["optimal"] = OptimalFlag(r.found, r.sequence.size(), best);
  j["episodes"] = r.episodes;
  j["oracle_calls"] = r.oracle_calls;
  j["first_optimal_episode"] = proven ? r.FirstOptimalEpisode(static_cast<int>(best.sequence.size())) : -1;
  j["converged"] = r.converged;
  j["stopped"] = limited ? ordered_json(r.stopped.empty() ? best.certificate.stopped : r.stopped) : ordered_json(nullptr);
  j["tree_nodes"] = r.tree_nodes;
  j["final_epsilon"] = r.final_epsilon;
  j["qbar_final"] = r.qbar.empty() ? 0.0 : r.qbar.back();
  j["optimum"] = {{"sequence", best.sequence},
                  {"level", best.sequence.size()},
                  {"certificate", CertificateJson(best.certificate)},
                  {"search_oracle_calls", best.oracle_calls}};
  if (!Emit(a, oracle.get(), r.sequence, r.found && !limited, {{"train_seconds", train_seconds}}, &j)) {
    const std::string seq = Joined(r.sequence, " -> ");
    const char* verdict = !r.found                 ? "  (target not reached)"
                          : j["optimal"].is_null()  ? "  (optimality unknown)"
                          : j["optimal"].get<bool>() ? "  (optimal)"
                                                     : "  (not optimal)";
    std::printf("sequence: %s%s\n", seq.empty() ? "(none)" : seq.c_str(), verdict);
    std::printf("episodes %d, oracle calls %d, 1st* %d, %s, tree nodes %d, %.3f s\n", r.episodes,
                r.oracle_calls, j["first_optimal_episode"].get<int>(),
                limited ? "stopped at the time limit" : r.converged ? "steady state" : "stopped at Ep_max",
                r.tree_nodes, train_seconds);
  }
  return LimitedExit(limited, r.found);
}

namespace {

// The Python that draws the plots (Debian's, where python3-matplotlib lives, before any
// other on PATH), or "" when none has matplotlib.
std::string Plotter() {
  for (const std::string& python : {std::string("/usr/bin/python3"), FindProgram("python3")}) {
    if (!python.empty() && ::access(python.c_str(), X_OK) == 0 &&
        RunProgram({python, "-c", "import matplotlib"}) == 0) {
      return python;
    }
  }
  return "";
}

// Draws the bench's CSV with tools/plot_bench.py (matplotlib) into `png`.
void PlotBench(const std::string& csv_text, const std::string& png, const std::string& title) {
  const std::string csv_path = png + ".csv.tmp." + std::to_string(::getpid());
  WriteText(csv_path, csv_text);
  const std::string script = (fs::path(scene::DataDir()) / "tools" / "plot_bench.py").string();
  const int rc = RunProgram({Plotter(), script, csv_path, png, "--title", title});
  std::error_code ec;
  fs::remove(csv_path, ec);
  if (rc != 0) throw InputError({InputProblem{png, 0, 0, "the plot could not be drawn (plot_bench.py exit " + std::to_string(rc) + ")"}});
}

// How the hand held what the feasible calls moved, on stderr.
void PrintGrip(const PhysicsOracle& physics) {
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
  std::fprintf(stderr,
               "  grip: %d held by friction, %d by a weld; in the hand at most %.1f mm slip and %.1f deg turn; "
               "placed at most %.1f deg from upright\n",
               friction, weld, 1e3 * slip, turn, placed);
}

// Wall time per motion-layer call by how it ended, on stderr (timings are not part of the
// deterministic answer).
void PrintCallTimes(const PhysicsOracle& physics) {
  std::map<std::string, std::vector<double>> by_outcome;
  for (const PhysicsOracle::CallRecord& c : physics.calls()) by_outcome[c.OutcomeName()].push_back(c.seconds);
  for (auto& [outcome, t] : by_outcome) {
    std::sort(t.begin(), t.end());
    const size_t m = t.size() / 2;
    const double median = t.size() % 2 == 1 ? t[m] : 0.5 * (t[m - 1] + t[m]);
    std::fprintf(stderr, "  calls %-20s %4zu  median %7.3f s  max %7.3f s\n", outcome.c_str(), t.size(),
                 median, t.back());
  }
  PrintGrip(physics);
}

// Analysis of a set-dependent oracle: counts by sets, the optimum by the certified search.
ordered_json AnalyzeBySets(taskplan::FeasibilityOracle* oracle) {
  const Stopwatch clock;
  const taskplan::SetCount c = taskplan::CountBySets(*oracle);
  std::fprintf(stderr, "  analyze: counted by sets (%lld sets in the largest layer), %.2f s%s%s\n",
               static_cast<long long>(c.largest_layer), clock.Seconds(), c.complete ? "" : "; out of reach: ",
               c.why_not.c_str());
  const taskplan::SearchResult best = Certified(oracle, false, false);
  const double total = taskplan::TotalSequences(static_cast<int>(oracle->Obstacles().size()));
  ordered_json j;
  j["method"] = "sets";
  j["solvable"] = best.found;
  j["optimal"] = best.sequence;
  j["optimal_level"] = best.sequence.size();
  j["optimal_sequences"] = c.complete ? CountJson(c.optimal) : ordered_json(nullptr);
  j["feasible_sequences"] = c.complete ? CountJson(c.feasible) : ordered_json(nullptr);
  j["xi_t"] = total;
  j["xi_opt_over_xi_t"] = c.complete ? ordered_json(static_cast<double>(c.optimal / total)) : ordered_json(nullptr);
  j["xi_over_xi_t"] = c.complete ? ordered_json(static_cast<double>(c.feasible / total)) : ordered_json(nullptr);
  j["oracle_calls"] = c.complete ? CountJson(c.questions) : ordered_json(nullptr);
  j["truncated"] = !c.complete;
  if (!c.complete) j["count_out_of_reach"] = c.why_not;
  j["certificate"] = CertificateJson(best.certificate);
  return j;
}

// Analysis of an oracle whose answers depend on the order: bounded enumeration.
ordered_json AnalyzeByEnumeration(taskplan::FeasibilityOracle* oracle) {
  const taskplan::ScenarioAnalysis x = Exhaustive(oracle, kUnbounded, true);
  ordered_json j;
  j["method"] = "enumeration";
  // cut short before any sequence reached the target: not known
  j["solvable"] = x.solvable || !x.truncated ? ordered_json(x.solvable) : ordered_json(nullptr);
  j["optimal"] = x.optimal;
  j["optimal_level"] = x.optimal_level;
  j["optimal_sequences"] = x.optimal_count;
  j["feasible_sequences"] = x.feasible_count;
  j["xi_t"] = x.total_sequences;
  j["xi_opt_over_xi_t"] = x.OptimalRatio();
  j["xi_over_xi_t"] = x.FeasibleRatio();
  j["oracle_calls"] = x.oracle_calls;
  j["truncated"] = x.truncated;
  if (!x.stopped.empty()) j["stopped"] = x.stopped;
  return j;
}

}  // namespace

int Analyze(const PlanArgs& a) {
  ApplyLimits(a);
  std::unique_ptr<taskplan::FeasibilityOracle> oracle = MakeOracle(a);
  if (!a.cache.empty()) CheckOutputFolder(a.cache), oracle->LoadCache(a.cache);
  const SaveCacheOnUnwind keep(oracle.get(), a.cache);
  ordered_json j;
  j["source"] = a.synthetic.empty() ? a.scene : a.synthetic;
  j["obstacles"] = oracle->Obstacles().size();
  j.update(oracle->SetDependent() ? AnalyzeBySets(oracle.get()) : AnalyzeByEnumeration(oracle.get()));
  if (!a.cache.empty()) oracle->SaveCache(a.cache);
  if (const auto* physics = dynamic_cast<const PhysicsOracle*>(oracle.get())) PrintCallTimes(*physics);
  const bool limited = TimeLimitPassed();
  if (limited && !j.contains("stopped")) j["stopped"] = j["certificate"]["stopped"];
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    const std::string seq = Joined(j["optimal"].get<std::vector<std::string>>(), " -> ");
    const std::string such = j["optimal_sequences"].is_null() ? std::string("how many such: out of reach")
                                                               : j["optimal_sequences"].dump() + " such";
    const bool partial = j["truncated"].get<bool>();
    if (j.contains("stopped")) std::printf("stopped: %s\n", j["stopped"].get<std::string>().c_str());
    std::printf("%s: %s (level %d, %s%s)\n", partial ? "shortest found" : "optimum",
                seq.empty() ? (partial ? "none yet" : "none") : seq.c_str(),
                j["optimal_level"].get<int>(), partial && !j["optimal_sequences"].is_null() ? "at least " : "",
                such.c_str());
    if (j["feasible_sequences"].is_null()) {
      std::printf("feasible sequences: out of reach (%s) of xi_t = %.6g\n",
                  j.value("count_out_of_reach", std::string()).c_str(), j["xi_t"].get<double>());
    } else {
      std::printf("feasible sequences xi = %s%s of xi_t = %.6g; xi*/xi_t = %.3g%%, xi/xi_t = %.3g%%\n",
                  partial ? "at least " : "", j["feasible_sequences"].dump().c_str(), j["xi_t"].get<double>(),
                  100.0 * j["xi_opt_over_xi_t"].get<double>(), 100.0 * j["xi_over_xi_t"].get<double>());
    }
  }
  return LimitedExit(limited, j["solvable"] == true);
}

int Bench(const PlanArgs& a, int runs, const std::vector<std::string>& policy_names,
          const std::string& csv, const std::string& plot, int threads_wanted, bool count) {
  ApplyLimits(a);
  int threads = threads_wanted;
  if (runs < 1 || runs > 100000) throw InputError("--runs: expected 1 to 100000");
  if (!plot.empty()) {
    CheckOutputFolder(plot);
    if (Plotter().empty()) {
      throw InputError("--plot: needs python3 with matplotlib (tools/setup installs python3-matplotlib)");
    }
  }
  if (!csv.empty()) CheckOutputFolder(csv);
  const taskplan::QTreeOptions options = OptionsOf(a);
  std::vector<taskplan::Policy> policies;
  for (const std::string& p : policy_names) policies.push_back(taskplan::ParsePolicy(p));
  std::unique_ptr<taskplan::FeasibilityOracle> proto = MakeOracle(a);
  if (!a.cache.empty()) CheckOutputFolder(a.cache), proto->LoadCache(a.cache);
  const SaveCacheOnUnwind keep(proto.get(), a.cache);
  auto* synthetic = dynamic_cast<taskplan::SyntheticOracle*>(proto.get());
  const taskplan::SearchResult best = Certified(proto.get(), a.lookahead, synthetic == nullptr);
  if (!best.certificate.proven || !best.found) {
    std::fprintf(stderr, "bench: the optimum is not proven; optimal shares count the shortest found\n");
  }
  if (count) {
    const ordered_json c = synthetic != nullptr ? AnalyzeBySets(proto.get()) : AnalyzeByEnumeration(proto.get());
    std::fprintf(stderr, "bench: feasible sequences xi = %s of xi_t = %.6g (%s)\n", c["feasible_sequences"].dump().c_str(),
                 c["xi_t"].get<double>(), c["method"].get<std::string>().c_str());
  }
  if (synthetic == nullptr) threads = 1;  // one physics world, answers shared by every training
  std::fprintf(stderr, "bench: %d runs per policy, seeds 1..%d, optimum level %zu\n", runs, runs,
               best.sequence.size());
  const Stopwatch clock;
  std::vector<taskplan::BenchRun> result = taskplan::RunBench(
      [&]() -> std::unique_ptr<taskplan::FeasibilityOracle> {
        if (synthetic != nullptr) return std::make_unique<taskplan::SyntheticOracle>(*synthetic);
        return std::make_unique<ForwardingOracle>(proto.get());
      },
      policies, runs, options, static_cast<int>(best.sequence.size()), threads);
  if (!a.cache.empty()) proto->SaveCache(a.cache);
  const size_t planned = result.size();
  result.erase(std::remove_if(result.begin(), result.end(), [](const taskplan::BenchRun& r) { return !r.finished; }),
               result.end());
  if (result.size() < planned) {
    std::fprintf(stderr, "bench: the time limit was reached after %zu of %zu runs; the figures count those\n",
                 result.size(), planned);
  }
  const std::vector<taskplan::PolicySummary> summary = taskplan::Summarize(result);
  std::cout << taskplan::FormatTable(summary);
  std::fprintf(stderr, "bench: %zu runs in %.3f s\n", result.size(), clock.Seconds());
  if (!csv.empty()) WriteText(csv, taskplan::FormatCsv(result));
  if (!plot.empty() && !result.empty()) {
    PlotBench(taskplan::FormatCsv(result), plot, fs::path(!a.synthetic.empty() ? a.synthetic : a.scene).stem().string());
    std::fprintf(stderr, "bench: wrote %s\n", plot.c_str());
  }
  return static_cast<int>(result.size() < planned ? ExitCode::kLimitReached : ExitCode::kOk);
}

int SynthGenerate(int objects, int level, uint64_t seed, const std::string& out) {
  if (!out.empty() && out != "-") CheckOutputFolder(out);
  const Stopwatch clock;
  const taskplan::SyntheticProblem p = taskplan::GenerateSynthetic(objects, level, seed);
  std::string comment = "generated by: qtree synth generate --objects " + std::to_string(objects) +
                        " --level " + std::to_string(level) + " --seed " + std::to_string(seed) + "\n" +
                        "unique optimum: " + Joined(p.optimum, " -> ") + " (level " + std::to_string(level) +
                        "), found in " + std::to_string(p.tries) + " draws";
  const std::string text = taskplan::SyntheticToYaml(p, comment);
  if (out.empty() || out == "-") {
    std::cout << text;
  } else {
    WriteText(out, text);
  }
  std::fprintf(stderr, "synth generate: %d objects, unique optimum at level %d after %d draws, %.3f s%s%s\n",
               objects, level, p.tries, clock.Seconds(), out.empty() || out == "-" ? "" : ", wrote ",
               out.empty() || out == "-" ? "" : out.c_str());
  return static_cast<int>(ExitCode::kOk);
}

namespace {

// What bench and synth generate are given beyond the plan options.
struct BenchArgs {
  int runs = 50, threads = 0;
  std::vector<std::string> policies = {"lrnd", "hlrnd", "heg"};
  std::string csv, plot;
  bool count = false;
};
struct SynthArgs {
  int objects = 20, level = 5;
  uint64_t seed = 1;
  std::string out;
};

}  // namespace

void AddPlanCommands(CLI::App& app, CLI::App* scene_cmd, int* code) {
  auto pa = std::make_shared<PlanArgs>();
  auto b = std::make_shared<BenchArgs>();
  auto g = std::make_shared<SynthArgs>();
  // plan
  auto add_plan_options = [pa](CLI::App* cmd) {
    cmd->add_option("SCENE", pa->scene, "scene YAML file");
    cmd->add_option("--synthetic", pa->synthetic, "synthetic oracle YAML instead of a scene");
    cmd->add_option("--max-episodes", pa->max_episodes, "Ep_max (default 5000)");
    cmd->add_option("--beta", pa->beta, "steady-state threshold on Qbar (default 1e-3)");
    cmd->add_flag("--no-physics", pa->no_physics,
                  "scene oracle: plan and STPIK-check only, no MuJoCo run");
    cmd->add_option("--cache", pa->cache, "persistent oracle cache file");
    cmd->add_option("--steady-episodes", pa->steady_episodes,
                    "consecutive steady episodes that stop training (default 100)");
    cmd->add_flag("--lookahead", pa->lookahead,
                  "search: ask the plan's unasked objects in the same batch (more calls, fewer rounds)");
    cmd->add_option("--time-limit", pa->time_limit,
                    "stop after this many seconds, the cache kept (exit 3; default none)");
    cmd->add_option("--memory-limit", pa->memory_limit,
                    "MB of data the run may hold (default 2048; 0 none); past it: exit 3, the cache kept");
    cmd->add_option("--oracle-threads", pa->threads,
                    "scene oracle: physics worlds answering a batch of questions at once (default 2)");
  };
  CLI::App* plan = app.add_subcommand("plan", "train a Q-Tree and print the optimal sequence");
  add_plan_options(plan);
  plan->add_flag("--count-optimal", pa->count_optimal,
                 "search: also count the optimum's sequences (asks the target after every feasible prefix one shorter)");
  plan->add_option("--policy", pa->policy,
                   "rnd, lrnd, hlrnd, heg (the paper's), bheg (blocker-informed heg) or search "
                   "(the blocker-guided planner); default heg");
  plan->add_option("--seed", pa->seed, "random seed (default 1)");
  plan->add_flag("--json", pa->json, "print the result as JSON");
  plan->add_option("--out", pa->out, "also write the result JSON to this file");
  plan->add_flag("--quiet", pa->quiet, "no progress on stderr");
  plan->callback([pa, code] { *code = Plan(*pa); });

  // exhaustive search, on a synthetic oracle (qtree analyze) or a scene (qtree scene analyze)
  for (CLI::App* analyze : {app.add_subcommand("analyze", "exhaustive search: optimum, xi, xi_t"),
                            scene_cmd->add_subcommand("analyze", "exhaustive search on a scene")}) {
    add_plan_options(analyze);
    analyze->add_flag("--json", pa->json, "print the result as JSON");
    analyze->callback([pa, code] { *code = Analyze(*pa); });
  }

  CLI::App* bench = app.add_subcommand("bench", "repeat trainings per policy (Tables 1-3)");
  add_plan_options(bench);
  bench->add_option("--runs", b->runs, "trainings per policy, seeds 1..runs (default 50)");
  bench->add_option("--policies", b->policies, "policies to compare (default lrnd hlrnd heg)");
  bench->add_option("--csv", b->csv, "write every run as CSV");
  bench->add_option("--plot", b->plot, "write Fig. 4 and 5 (1st*, episodes, MP calls) as PNG");
  bench->add_option("--threads", b->threads, "worker threads (default: all cores)");
  bench->add_flag("--count", b->count, "also count the feasible sequences (xi, as analyze does)");
  bench->callback([pa, b, code] { *code = Bench(*pa, b->runs, b->policies, b->csv, b->plot, b->threads, b->count); });

  // synthetic problems
  CLI::App* synth = app.add_subcommand("synth", "synthetic oracle problems");
  synth->require_subcommand(1);
  CLI::App* synth_gen = synth->add_subcommand("generate", "write a random problem with a unique optimum");
  synth_gen->add_option("--objects", g->objects, "number of obstacles (1..500)")->required();
  synth_gen->add_option("--level", g->level, "level of the unique optimum (2..objects+1)")->required();
  synth_gen->add_option("--seed", g->seed, "random seed")->required();
  synth_gen->add_option("-o,--out", g->out, "output YAML file (default stdout)");
  synth_gen->callback([g, code] { *code = SynthGenerate(g->objects, g->level, g->seed, g->out); });

}

}  // namespace qtree::cli
