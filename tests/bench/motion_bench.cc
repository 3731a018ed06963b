// Benchmark: wall time of one relocation call by outcome.
#include <benchmark/benchmark.h>

#include "motion/relocator.h"
#include "scene/scene_loader.h"

namespace {

using qtree::motion::RelocationOptions;
using qtree::motion::Relocator;

std::string Scene(const char* name) { return std::string(QTREE_DATA_DIR) + "/scenes/" + name + ".yaml"; }

// The target of scenario 3 at the start: refused during planning (occluded).
void BM_InfeasibleInPlanning(benchmark::State& state) {
  const auto scene = qtree::scene::LoadScene(Scene("scenario3"));
  qtree::sim::World world(scene);
  const Relocator relocator(scene, RelocationOptions{});
  bool feasible = true;
  for (auto _ : state) feasible = relocator.Relocate(world, scene.target.name, scene.target_place).feasible;
  state.counters["feasible"] = feasible;
}
BENCHMARK(BM_InfeasibleInPlanning)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// free_test's box B to its slot from a fresh world each time, with or without physics.
void RelocateB(benchmark::State& state, bool physics) {
  const auto scene = qtree::scene::LoadScene(Scene("free_test"));
  RelocationOptions options;
  options.physics = physics;
  const Relocator relocator(scene, options);
  bool feasible = false;
  for (auto _ : state) {
    state.PauseTiming();
    qtree::sim::World world(scene);
    state.ResumeTiming();
    feasible = relocator.Relocate(world, "B", scene.zone.slots[0]).feasible;
  }
  state.counters["feasible"] = feasible;
}

void BM_FeasibleWithPhysics(benchmark::State& state) { RelocateB(state, true); }
BENCHMARK(BM_FeasibleWithPhysics)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

// The same move planned and STPIK-checked only.
void BM_FeasiblePlanningOnly(benchmark::State& state) { RelocateB(state, false); }
BENCHMARK(BM_FeasiblePlanningOnly)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
