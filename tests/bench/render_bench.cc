// Benchmark: off-screen frames per second on scenario 3 (the raw draw rate, one thread), at
// 640x480 and at the main job's 480x360 (shadows on, and off as render draws its frames; then
// the draft renderer a move's frames are drawn with); and a frame drawn as render draws a
// move's frames and PNG-encoded at the fast level.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "render/renderer.h"
#include "scene/scene_loader.h"

namespace {

void BM_RenderFrame(benchmark::State& state) {
  const auto scene = qtree::scene::LoadScene(std::string(QTREE_DATA_DIR) + "/scenes/arc_n15.yaml");
  qtree::sim::World world(scene);
  qtree::render::OffscreenRenderer renderer(world, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                            state.range(4) != 0);
  renderer.set_shadows(state.range(2) != 0);
  renderer.set_reflections(state.range(3) != 0);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(world, "front").rgb[0]);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)->Args({640, 480, 1, 1, 0})->Args({480, 360, 1, 1, 0})->Args({480, 360, 0, 1, 0})->Args({480, 360, 0, 0, 0})->Args({480, 360, 0, 0, 1})->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_RenderAndEncode(benchmark::State& state) {
  const auto scene = qtree::scene::LoadScene(std::string(QTREE_DATA_DIR) + "/scenes/arc_n15.yaml");
  qtree::sim::World world(scene);
  qtree::render::OffscreenRenderer renderer(world, 480, 360, true);
  renderer.set_shadows(false);  // as render draws its frames
  renderer.set_reflections(false);
  const std::string path = "/tmp/qtree_bench_render_" + std::to_string(::getpid()) + ".png";
  for (auto _ : state) qtree::render::WritePng(renderer.Render(world, "front"), path, 1);
  std::remove(path.c_str());
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderAndEncode)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
