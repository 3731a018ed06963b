// Benchmark: off-screen frames per second at 640x480 on scenario 3.
#include <benchmark/benchmark.h>

#include "render/renderer.h"
#include "scene/scene_loader.h"

namespace {

void BM_RenderFrame(benchmark::State& state) {
  const auto scene = qtree::scene::LoadScene(std::string(QTREE_DATA_DIR) + "/scenes/scenario3.yaml");
  qtree::sim::World world(scene);
  qtree::render::OffscreenRenderer renderer(world, 640, 480);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(world, "front").rgb[0]);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
