// Benchmark: physics steps per second of World on a scene with the arm holding home.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "scene/scene_loader.h"
#include "sim/world.h"

namespace {

std::string ScenePath() {
  const char* env = std::getenv("QTREE_BENCH_SCENE");
  return env ? env : std::string(QTREE_DATA_DIR) + "/scenes/arc_n15.yaml";
}

void BM_WorldStep(benchmark::State& state) {
  const qtree::scene::SceneSpec s = qtree::scene::LoadScene(ScenePath());
  qtree::sim::World world(s);
  for (auto _ : state) world.Step(1);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldStep)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
