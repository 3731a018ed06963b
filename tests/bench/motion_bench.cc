// Benchmark: wall time of one relocation call by outcome.
#include <benchmark/benchmark.h>

#include "motion/relocator.h"
#include "scene/scene_loader.h"

namespace {

using qtree::motion::RelocationOptions;
using qtree::motion::Relocator;

std::string Scene(const char* name) { return std::string(QTREE_DATA_DIR) + "/scenes/" + name + ".yaml"; }

// Scenario 3 at the start: O8 (in the crowd on the left) refused during planning, every
// approach blocked; the target refused too, its clear headings failing the STPIK check.
void Refused(benchmark::State& state, const char* object) {
  const auto scene = qtree::scene::LoadScene(Scene("arc_n15"));
  qtree::sim::World world(scene);
  const Relocator relocator(scene, RelocationOptions{});
  bool feasible = true;
  for (auto _ : state) {
    feasible = relocator.Relocate(world, object, qtree::motion::FreeDestinations(world, scene, object)).feasible;
  }
  state.counters["feasible"] = feasible;
}
void BM_InfeasibleInPlanning(benchmark::State& state) { Refused(state, "O8"); }
void BM_TargetInfeasibleInCheck(benchmark::State& state) { Refused(state, "target"); }
BENCHMARK(BM_TargetInfeasibleInCheck)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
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

// Scenario 3 at the start, as the oracle asks (free slots): O7 (the chain's free end) with
// physics, and O6 (occluded by O7; its clear headings fail the STPIK check).
void RelocateInScenario3(benchmark::State& state, const char* object, bool expect) {
  const auto scene = qtree::scene::LoadScene(Scene("arc_n15"));
  const Relocator relocator(scene, RelocationOptions{});
  bool feasible = !expect;
  double simulated = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    qtree::sim::World world(scene);
    state.ResumeTiming();
    const auto r = relocator.Relocate(world, object, qtree::motion::FreeDestinations(world, scene, object));
    feasible = r.feasible;
    simulated = r.timing.simulated;
  }
  state.counters["feasible"] = feasible;
  // simulated seconds per call, and the physics steps per wall second they took
  state.counters["simulated_s"] = simulated;
  state.counters["sim_steps_per_s"] = benchmark::Counter(
      simulated / scene.physics.timestep * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  if (feasible != expect) state.SkipWithError("the scene no longer has the measured structure");
}

void BM_Scenario3FeasibleWithPhysics(benchmark::State& state) { RelocateInScenario3(state, "O7", true); }
BENCHMARK(BM_Scenario3FeasibleWithPhysics)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

void BM_Scenario3RefusedInCheck(benchmark::State& state) { RelocateInScenario3(state, "O6", false); }
BENCHMARK(BM_Scenario3RefusedInCheck)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
