// Benches of repeated trainings (the paper's Tables 1-3) and synthetic problems.
#include <algorithm>
#include <filesystem>
#include <memory>

#include "api/bench.h"
#include "api/plan.h"
#include "api/plan_support.h"
#include "api/util.h"
#include "common/error.h"
#include "common/format.h"
#include "taskplan/synthetic_generator.h"
#include "taskplan/synthetic_oracle.h"

namespace qtree::api {

namespace fs = std::filesystem;

namespace {

// Forwards to another oracle (shared by the trainings of a bench on one physics scene).
class ForwardingOracle : public taskplan::FeasibilityOracle {
 public:
  explicit ForwardingOracle(taskplan::FeasibilityOracle* inner) : inner_(inner) {}
  std::vector<std::string> Obstacles() const override { return inner_->Obstacles(); }
  std::string Target() const override { return inner_->Target(); }
  std::string ContentHash() const override { return inner_->ContentHash(); }

 protected:
  taskplan::Answer DoAsk(const taskplan::Sequence& s, const std::string& o) override { return inner_->Ask(s, o); }
  std::vector<taskplan::Answer> DoAskMany(const std::vector<taskplan::Question>& q) override {
    return inner_->AskMany(q);
  }

 private:
  taskplan::FeasibilityOracle* inner_;
};

}  // namespace

BenchResult Bench(const Problem& problem, const BenchOptions& options) {
  options.Validate();
  const Limits limits(options);
  int threads = options.threads;
  if (!options.plot.empty()) {
    CheckOutputFolder(options.plot);
    if (Plotter().empty()) {
      throw InputError("--plot: needs python3 with matplotlib (tools/setup installs python3-matplotlib)");
    }
  }
  if (!options.csv.empty()) CheckOutputFolder(options.csv);
  const taskplan::QTreeOptions training = TrainingOptionsOf(options);
  std::vector<taskplan::Policy> policies;
  for (const std::string& p : options.policies) policies.push_back(taskplan::ParsePolicy(p));
  std::shared_ptr<taskplan::FeasibilityOracle> proto = OracleOf(problem, options);
  const SaveCacheOnUnwind keep(proto.get(), options.cache);
  auto* synthetic = dynamic_cast<taskplan::SyntheticOracle*>(proto.get());
  const taskplan::SearchResult best = Certified(proto.get(), options, synthetic == nullptr);
  BenchResult r;
  r.optimal_level = static_cast<int>(best.sequence.size());
  r.optimum_proven = best.certificate.proven && best.found;
  if (!r.optimum_proven) {
    Warn(options, "bench", "bench: the optimum is not proven; optimal shares count the shortest found");
  }
  if (options.count) {
    const AnalysisResult c = synthetic != nullptr ? AnalyzeBySets(proto.get(), options)
                                                  : AnalyzeByEnumeration(proto.get(), options);
    Warn(options, "bench", Format("bench: feasible sequences xi = %s of xi_t = %.6g (%s)",
                                  CountJson(c.feasible_sequences).dump().c_str(), c.xi_t, c.method.c_str()));
  }
  if (synthetic == nullptr) threads = 1;  // one oracle, answers shared by every training
  Tell(options, "bench",
       Format("bench: %d runs per policy, seeds %llu..%llu, optimum level %zu", options.runs,
              static_cast<unsigned long long>(options.first_seed),
              static_cast<unsigned long long>(options.first_seed + options.runs - 1), best.sequence.size()));
  const Stopwatch clock;
  std::vector<taskplan::BenchRun> runs = taskplan::RunBench(
      [&]() -> std::unique_ptr<taskplan::FeasibilityOracle> {
        if (synthetic != nullptr) return std::make_unique<taskplan::SyntheticOracle>(*synthetic);
        return std::make_unique<ForwardingOracle>(proto.get());
      },
      policies, options.runs, training, r.optimal_level, threads, options.first_seed);
  if (!options.cache.empty()) proto->SaveCache(options.cache);
  r.planned = runs.size();
  runs.erase(std::remove_if(runs.begin(), runs.end(), [](const taskplan::BenchRun& b) { return !b.finished; }),
             runs.end());
  if (runs.size() < r.planned) {
    Warn(options, "bench",
         Format("bench: the time limit was reached after %zu of %zu runs; the figures count those", runs.size(),
                r.planned));
  }
  r.runs = std::move(runs);
  r.summary = taskplan::Summarize(r.runs);
  r.published = problem.published();
  r.seconds = clock.Seconds();
  Tell(options, Progress::Done("bench", r.seconds, Format("bench: %zu runs in %.3f s", r.runs.size(), r.seconds)));
  if (!options.csv.empty()) WriteText(options.csv, r.Csv());
  if (!options.plot.empty() && !r.runs.empty()) {
    PlotBench(r.Csv(), options.plot, fs::path(problem.source()).stem().string());
    Warn(options, "bench", "bench: wrote " + options.plot);
  }
  return r;
}

std::string BenchResult::Table() const { return taskplan::FormatTable(summary, published); }
std::string BenchResult::Csv() const { return taskplan::FormatCsv(runs); }

SyntheticText GenerateSynthetic(int objects, int level, uint64_t seed) {
  const taskplan::SyntheticProblem p = taskplan::GenerateSynthetic(objects, level, seed);
  const std::string comment = "generated by: qtree synth generate --objects " + std::to_string(objects) +
                              " --level " + std::to_string(level) + " --seed " + std::to_string(seed) + "\n" +
                              "unique optimum: " + Joined(p.optimum, " -> ") + " (level " + std::to_string(level) +
                              "), found in " + std::to_string(p.tries) + " draws";
  return {taskplan::SyntheticToYaml(p, comment), p.optimum, p.tries};
}

}  // namespace qtree::api
