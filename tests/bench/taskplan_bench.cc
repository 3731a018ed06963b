// Benchmark: Q-Tree trainings per second on the paper-shaped synthetic scenarios, per policy;
// the blocker-guided search and the blocker-informed policy on the bundled generated problems;
// counting feasible sequences by sets.
#include <benchmark/benchmark.h>

#include <string>

#include "taskplan/blocker_search.h"
#include "taskplan/qtree.h"
#include "taskplan/set_count.h"
#include "taskplan/synthetic_oracle.h"

namespace {

using qtree::taskplan::Policy;

// Trainings from scratch with seeds 1, 2, ..., one per iteration; the counters give the mean
// episodes and oracle calls.
void TrainRepeatedly(benchmark::State& state, const qtree::taskplan::SyntheticOracle& proto, Policy policy,
                     const std::string& label) {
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
  state.SetLabel(label + " " + qtree::taskplan::PolicyName(policy));
  state.counters["trainings_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                         benchmark::Counter::kIsRate);
  state.counters["episodes"] = episodes / state.iterations();
  state.counters["oracle_calls"] = calls / state.iterations();
}

void BM_Train(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto proto = qtree::taskplan::SyntheticOracle::FromFile(
      std::string(QTREE_DATA_DIR) + "/scenes/synthetic/paper_n" + std::to_string(n) + ".yaml");
  TrainRepeatedly(state, proto, static_cast<Policy>(state.range(1)), "N=" + std::to_string(n));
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

qtree::taskplan::SyntheticOracle Bundled(const std::string& name) {
  return qtree::taskplan::SyntheticOracle::FromFile(std::string(QTREE_DATA_DIR) + "/scenes/synthetic/" + name +
                                                     ".yaml");
}

const char* const kProblems[] = {"paper_n15", "gen_n20_l6", "gen_n30_l8", "gen_n40_l10"};

// One blocker-guided search from scratch.
void BM_Search(benchmark::State& state) {
  const auto proto = Bundled(kProblems[state.range(0)]);
  int calls = 0;
  for (auto _ : state) {
    qtree::taskplan::SyntheticOracle oracle(proto);
    const auto r = qtree::taskplan::BlockerSearch(&oracle, qtree::taskplan::SearchOptions{});
    calls = r.oracle_calls;
    benchmark::DoNotOptimize(r.sequence.data());
  }
  state.SetLabel(kProblems[state.range(0)]);
  state.counters["oracle_calls"] = calls;
}
BENCHMARK(BM_Search)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// One training with the blocker-informed policy, and with H-eps-greedy, on the generated ones.
void BM_TrainGenerated(benchmark::State& state) {
  TrainRepeatedly(state, Bundled(kProblems[state.range(0)]), static_cast<Policy>(state.range(1)),
                  kProblems[state.range(0)]);
}
BENCHMARK(BM_TrainGenerated)->ArgsProduct({{1, 3}, {3, 4}})->Unit(benchmark::kMillisecond);

// xi of gen_n20_l6 (6.4e12 feasible sequences) by sets.
void BM_CountBySets(benchmark::State& state) {
  const auto oracle = Bundled("gen_n20_l6");
  for (auto _ : state) benchmark::DoNotOptimize(qtree::taskplan::CountBySets(oracle).feasible);
}
BENCHMARK(BM_CountBySets)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
