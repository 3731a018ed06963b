// The planning commands: arguments in, the API's results out.
#include "cli/plan_commands.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "api/analyze.h"
#include "api/bench.h"
#include "api/fidelity.h"
#include "api/plan.h"
#include "api/util.h"
#include "cli/flags.h"
#include "common/error.h"
#include "common/files.h"
#include "common/interrupt.h"

namespace qtree::cli {

namespace {

// What names a problem on the command line: a scene or --synthetic FILE.
struct Source {
  std::string scene, synthetic;
  void Add(CLI::App* cmd) {
    cmd->add_option("SCENE", scene, "scene YAML file");
    cmd->add_option("--synthetic", synthetic, "synthetic oracle YAML instead of a scene");
  }
  api::Problem Problem() const {
    if (!synthetic.empty()) return api::Problem::LoadSynthetic(synthetic);
    if (scene.empty()) throw InputError("give a SCENE or --synthetic FILE");
    return api::Problem::OfScene(api::Scene::Load(scene));
  }
};

// The exit code of an outcome, with a note on stderr when the time limit cut the run.
int ExitOf(api::Outcome outcome) {
  if (outcome == api::Outcome::kLimitReached) {
    std::fprintf(stderr, "qtree: the time limit was reached: the result above is partial\n");
  }
  return static_cast<int>(outcome);
}

// What a training command does not read.
const std::set<std::string> kNotAnalysis = {"policy", "seed", "max_episodes", "beta", "steady_episodes",
                                            "lookahead", "count_optimal"};

// The executable's process is qtree's own: beside the call's memory budget (the resident memory
// the call adds, checked at the check points, which stop with the partial result), its data is
// capped with setrlimit a quarter and 256 MB above it (the allocator's reserved arenas count
// there), so that a run growing faster than the checks still stops instead of swapping.
void LimitProcess(const api::PlanOptions& o) {
  if (o.memory_limit > 0.0 && !SetProcessMemoryLimit(1.25 * o.memory_limit + 256.0)) {
    throw InputError("--memory-limit: the system refused a limit of " + std::to_string(o.memory_limit) + " MB");
  }
}

// qtree plan.
void AddPlan(CLI::App& app, int* code) {
  CLI::App* plan = app.add_subcommand("plan", "train a Q-Tree and print the optimal sequence");
  auto source = std::make_shared<Source>();
  source->Add(plan);
  auto flags = std::make_shared<Flags<api::PlanOptions>>(plan);
  auto json = std::make_shared<bool>(false);
  auto out = std::make_shared<std::string>();
  plan->add_flag("--json", *json, "print the result as JSON");
  plan->add_option("--out", *out, "also write the result JSON to this file");
  plan->callback([=] {
    const api::PlanOptions options = flags->Get();
    LimitProcess(options);
    const api::Problem problem = source->Problem();
    if (!out->empty()) CheckOutputFolder(*out);
    const api::PlanResult r = api::Plan(problem, options);
    if (!out->empty()) WriteText(*out, r.ToJson() + "\n");
    std::cout << (*json ? r.ToJson() + "\n" : r.ToText()) << std::flush;
    *code = ExitOf(r.outcome());
  });
}

// qtree analyze and qtree scene analyze (with --compare).
void AddAnalyze(CLI::App& app, CLI::App* scene_cmd, int* code) {
  for (CLI::App* analyze : {app.add_subcommand("analyze", "exhaustive search: optimum, xi, xi_t"),
                            scene_cmd->add_subcommand("analyze", "exhaustive search on a scene")}) {
    auto source = std::make_shared<Source>();
    source->Add(analyze);
    auto flags = std::make_shared<Flags<api::PlanOptions>>(analyze, kNotAnalysis);
    auto json = std::make_shared<bool>(false);
    auto compare = std::make_shared<bool>(false);
    analyze->add_flag("--json", *json, "print the result as JSON");
    if (analyze->get_parent() == scene_cmd) {
      analyze->add_flag("--compare", *compare,
                        "ask both layers the kinematic analysis's questions: their disagreements by kind");
    }
    analyze->callback([=] {
      const api::PlanOptions options = flags->Get();
      LimitProcess(options);
      if (*compare) {
        if (source->scene.empty() || !source->synthetic.empty()) throw InputError("--compare: give a SCENE");
        const api::LayerComparison c = api::CompareLayers(api::Scene::Load(source->scene), options);
        std::cout << (*json ? c.ToJson() + "\n" : c.ToText()) << std::flush;
        *code = static_cast<int>(ExitCode::kOk);
        return;
      }
      const api::AnalysisResult r = api::Analyze(source->Problem(), options);
      std::cout << (*json ? r.ToJson() + "\n" : r.ToText()) << std::flush;
      *code = ExitOf(r.outcome());
    });
  }
}

// qtree bench.
void AddBench(CLI::App& app, int* code) {
  CLI::App* bench = app.add_subcommand("bench", "repeat trainings per policy (Tables 1-3)");
  auto source = std::make_shared<Source>();
  source->Add(bench);
  auto flags = std::make_shared<Flags<api::BenchOptions>>(bench, std::set<std::string>{"policy", "seed", "count_optimal"});
  bench->callback([=] {
    const api::BenchOptions options = flags->Get();
    LimitProcess(options);
    const api::BenchResult r = api::Bench(source->Problem(), options);
    std::cout << r.Table() << std::flush;
    *code = static_cast<int>(r.limited() ? ExitCode::kLimitReached : ExitCode::kOk);
  });
}

// qtree synth generate.
void AddSynth(CLI::App& app, int* code) {
  CLI::App* synth = app.add_subcommand("synth", "synthetic oracle problems");
  synth->require_subcommand(1);
  CLI::App* gen = synth->add_subcommand("generate", "write a random problem with a unique optimum");
  struct SynthArgs {
    int objects = 20, level = 5;
    uint64_t seed = 1;
    std::string out;
  };
  auto g = std::make_shared<SynthArgs>();
  gen->add_option("--objects", g->objects, "number of obstacles (1..500)")->required();
  gen->add_option("--level", g->level, "level of the unique optimum (2..objects+1)")->required();
  gen->add_option("--seed", g->seed, "random seed")->required();
  gen->add_option("-o,--out", g->out, "output YAML file (default stdout)");
  gen->callback([g, code] {
    const bool to_stdout = g->out.empty() || g->out == "-";
    if (!to_stdout) CheckOutputFolder(g->out);
    const api::Stopwatch clock;
    const api::SyntheticText p = api::GenerateSynthetic(g->objects, g->level, g->seed);
    if (to_stdout) {
      std::cout << p.yaml;
    } else {
      WriteText(g->out, p.yaml);
    }
    std::fprintf(stderr, "synth generate: %d objects, unique optimum at level %d after %d draws, %.3f s%s%s\n",
                 g->objects, g->level, p.tries, clock.Seconds(), to_stdout ? "" : ", wrote ",
                 to_stdout ? "" : g->out.c_str());
    *code = static_cast<int>(ExitCode::kOk);
  });
}

// qtree scene fidelity.
void AddFidelity(CLI::App* scene_cmd, int* code) {
  CLI::App* fidelity = scene_cmd->add_subcommand(
      "fidelity", "the physics questions of the analysis (or --plan) at the scene's physics and finer: flips, margins");
  auto scene = std::make_shared<std::string>();
  fidelity->add_option("SCENE", *scene, "the scene file")->required();
  auto flags = std::make_shared<Flags<api::FidelityOptions>>(fidelity);
  auto json = std::make_shared<bool>(false);
  fidelity->add_flag("--json", *json, "print the study as JSON");
  fidelity->callback([=] {
    const api::FidelityResult r = api::StudyFidelity(api::Scene::Load(*scene), flags->Get());
    std::cout << (*json ? r.ToJson() + "\n" : r.ToText()) << std::flush;
    *code = static_cast<int>(ExitCode::kOk);
  });
}

}  // namespace

void AddPlanCommands(CLI::App& app, CLI::App* scene_cmd, int* code) {
  AddPlan(app, code);
  AddAnalyze(app, scene_cmd, code);
  AddFidelity(scene_cmd, code);
  AddBench(app, code);
  AddSynth(app, code);
}

}  // namespace qtree::cli
