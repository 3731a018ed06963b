// Benchmark: Q-Tree trainings per second on the paper-shaped synthetic scenarios, per policy.
#include <benchmark/benchmark.h>

#include <string>

#include "taskplan/qtree.h"
#include "taskplan/synthetic_oracle.h"

namespace {

using qtree::taskplan::Policy;

void BM_Train(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Policy policy = static_cast<Policy>(state.range(1));
  const auto proto = qtree::taskplan::SyntheticOracle::FromFile(
      std::string(QTREE_DATA_DIR) + "/scenes/synthetic/paper_n" + std::to_string(n) + ".yaml");
  uint64_t seed = 0;
  double episodes = 0, calls = 0;
  for (auto _ : state) {
    qtree::taskplan::SyntheticOracle oracle(proto);
    qtree::taskplan::QTreeOptions o;
    o.policy = policy;
    o.seed = ++seed;
    qtree::taskplan::QTree tree(&oracle, o);
    const auto r = tree.Train();
    episodes += r.episodes;
    calls += r.oracle_calls;
    benchmark::DoNotOptimize(r.sequence.data());
  }
  state.SetLabel(std::string("N=") + std::to_string(n) + " " + qtree::taskplan::PolicyName(policy));
  state.counters["trainings_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                         benchmark::Counter::kIsRate);
  state.counters["episodes"] = episodes / state.iterations();
  state.counters["oracle_calls"] = calls / state.iterations();
}
BENCHMARK(BM_Train)->ArgsProduct({{5, 10, 15}, {1, 2, 3}})->Unit(benchmark::kMillisecond);

// A full 5000-episode training (steady-state stop disabled) on N = 15.
void BM_Train5000(benchmark::State& state) {
  const auto proto = qtree::taskplan::SyntheticOracle::FromFile(
      std::string(QTREE_DATA_DIR) + "/scenes/synthetic/paper_n15.yaml");
  for (auto _ : state) {
    qtree::taskplan::SyntheticOracle oracle(proto);
    qtree::taskplan::QTreeOptions o;
    o.policy = Policy::kHeg;
    o.beta = -0.0;  // never steady: run all 5000 episodes
    o.steady_episodes = 1 << 30;
    qtree::taskplan::QTree tree(&oracle, o);
    benchmark::DoNotOptimize(tree.Train().episodes);
  }
}
BENCHMARK(BM_Train5000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
