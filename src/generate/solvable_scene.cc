// Scenes with a known optimum.
#include "generate/solvable_scene.h"

#include <chrono>

#include "common/error.h"
#include "common/interrupt.h"
#include "motion/relocation.h"
#include "oracle/physics_oracle.h"
#include "scene/scene_generator.h"
#include "taskplan/blocker_search.h"

namespace qtree::generate {

namespace {

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string ProofText(const taskplan::Certificate& c) {
  std::string text = c.method;
  for (size_t i = 0; i < c.assumptions.size(); ++i) text += (i == 0 ? " assuming " : " and ") + c.assumptions[i];
  return text;
}

// The verdict on one layout: empty when its optimum is unique and at `level`.
std::string Judge(const taskplan::SearchResult& r, int level) {
  if (!r.certificate.stopped.empty()) return "search stopped: " + r.certificate.stopped;
  if (r.no_solution) return "no sequence reaches the target";
  if (!r.found || !r.certificate.proven) return "optimum not proven";
  const int found = static_cast<int>(r.sequence.size());
  if (found != level) return "optimum at level " + std::to_string(found);
  if (r.optimal_count != 1) return std::to_string(r.optimal_count) + " optimal sequences";
  return "";
}

}  // namespace

void ValidateSolvableOptions(const SolvableOptions& options) {
  scene::CheckChainCounts(options.obstacles, options.level);
  if (options.max_draws < 1 || options.max_draws > 1000) {
    throw InputError("--max-draws: expected 1 to 1000, got " + std::to_string(options.max_draws));
  }
  if (options.threads < 1 || options.threads > 64) {
    throw InputError("--oracle-threads: expected 1 to 64, got " + std::to_string(options.threads));
  }
}

SolvableScene GenerateSolvableScene(const SolvableOptions& options,
                                    const std::function<void(const DrawReport&)>& progress) {
  ValidateSolvableOptions(options);
  const auto start = std::chrono::steady_clock::now();
  SolvableScene out;
  motion::RelocationOptions relocation;
  relocation.physics = options.physics;
  taskplan::SearchOptions search;
  search.count_optimal = true;
  for (int draw = 1; draw <= options.max_draws && !out.found; ++draw) {
    ThrowIfInterrupted();
    DrawReport report;
    report.draw = draw;
    report.layout_seed = options.seed + 1000003ULL * static_cast<uint64_t>(draw - 1);
    const auto at = std::chrono::steady_clock::now();
    scene::SceneSpec layout;
    try {
      layout = scene::GenerateChainScene(options.obstacles, options.level, report.layout_seed, options.arm);
    } catch (const InputError& e) {  // this draw's ring and spacing hold fewer: the next one
      report.verdict = std::string("layout does not fit: ") + e.what();
      report.seconds = Since(at);
      out.draws.push_back(report);
      if (progress) progress(report);
      continue;
    }
    if (!options.meshes.empty()) layout = scene::WithMeshes(layout, options.meshes, report.layout_seed);
    oracle::PhysicsOracle oracle(layout, relocation, options.threads);
    const taskplan::SearchResult r = taskplan::BlockerSearch(&oracle, search);
    ThrowIfInterrupted();  // a search the time limit stopped: no verdict on this layout
    report.verdict = Judge(r, options.level);
    report.kept = report.verdict.empty();
    report.oracle_calls = r.oracle_calls;
    report.seconds = Since(at);
    if (report.kept) {
      report.verdict = "unique optimum at level " + std::to_string(options.level);
      out.found = true;
      out.scene = layout;
      out.optimum = r.sequence;
      out.proof = ProofText(r.certificate);
    }
    out.draws.push_back(report);
    if (progress) progress(report);
  }
  out.seconds = Since(start);
  return out;
}

}  // namespace qtree::generate
