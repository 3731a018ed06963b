// Tests for qtree.
#include "taskplan/qtree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "common/error.h"
#include "taskplan/bench.h"
#include "taskplan/exact_solver.h"
#include "taskplan/synthetic_generator.h"
#include "taskplan/synthetic_oracle.h"
#include "test_util.h"

namespace qtree::taskplan {
namespace {

SyntheticOracle Paper(int n) {
  return SyntheticOracle::FromFile(
      qtree::testing::DataPath("scenes/synthetic/paper_n" + std::to_string(n) + ".yaml"));
}

// One free obstacle A; the target needs A.
SyntheticOracle Tiny() {
  return SyntheticOracle("T", {"A"}, {{"A", {{}}}, {"T", {{"A"}}}});
}

TEST(QTree, EpsilonScheduleEndpoints) {
  QTreeOptions o;
  EXPECT_DOUBLE_EQ(QTree::Epsilon(o, 1), 1.0);
  EXPECT_NEAR(QTree::Epsilon(o, 5000), 1e-4, 1e-12);
  EXPECT_NEAR(QTree::Epsilon(o, 2500), std::pow(1e-4, 2499.0 / 4999.0), 1e-12);
}

TEST(QTree, RewardsAndTerminalNodesOnATinyScene) {
  SyntheticOracle oracle = Tiny();
  QTreeOptions o;
  o.policy = Policy::kHlrnd;
  o.seed = 3;
  QTree tree(&oracle, o);
  const TrainingResult r = tree.Train();
  // root: T refused (-1, terminal), A relocated; A -> T relocated (100, terminal)
  const Node& root = tree.nodes()[0];
  ASSERT_EQ(root.edges.size(), 2u);
  const Edge& refused = root.edges[0];
  EXPECT_EQ(tree.actions()[refused.action], "T");
  EXPECT_DOUBLE_EQ(refused.reward, -1.0);
  EXPECT_DOUBLE_EQ(refused.q, -1.0);
  EXPECT_TRUE(tree.nodes()[refused.child].terminal);
  const Edge& a = root.edges[1];
  EXPECT_DOUBLE_EQ(a.reward, 0.0);
  EXPECT_FALSE(tree.nodes()[a.child].terminal);
  ASSERT_EQ(tree.nodes()[a.child].edges.size(), 1u);
  const Edge& t = tree.nodes()[a.child].edges[0];
  EXPECT_DOUBLE_EQ(t.reward, 100.0);
  EXPECT_DOUBLE_EQ(t.q, 100.0);  // Eq. 5 keeps a terminal edge at its reward
  EXPECT_TRUE(tree.nodes()[t.child].terminal);
  // three distinct questions, each asked once
  EXPECT_EQ(r.oracle_calls, 3);
  EXPECT_EQ(oracle.computed_calls(), 3);
  EXPECT_EQ(r.sequence, (Sequence{"A", "T"}));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(a.q, 0.9 * 100.0, 0.9 * 100.0 * 0.01);  // Eq. 17 with one obstacle before T
}

TEST(QTree, ExtractFollowsTheHighestWeights) {
  SyntheticOracle oracle = Paper(5);
  QTree tree(&oracle, QTreeOptions{});
  // actions: O1..O5 = 0..4, T = 5; build root -> {O1: 60, O2: 70, T: -1}, O2 -> {T: 100, O1: 90}
  tree.AddEdgeForTest(0, 0, 60.0, 0.0, false);
  const int o2 = tree.AddEdgeForTest(0, 1, 70.0, 0.0, false);
  tree.AddEdgeForTest(0, 5, -1.0, -1.0, true);
  tree.AddEdgeForTest(o2, 5, 100.0, 100.0, true);
  tree.AddEdgeForTest(o2, 0, 90.0, 0.0, false);
  bool reaches = false;
  EXPECT_EQ(tree.Extract(&reaches), (Sequence{"O2", "T"}));
  EXPECT_TRUE(reaches);
  // a best edge that is refused ends the sequence without the target
  QTree other(&oracle, QTreeOptions{});
  other.AddEdgeForTest(0, 0, -1.0, -1.0, true);
  other.AddEdgeForTest(0, 1, -1.0, -1.0, true);
  EXPECT_TRUE(other.Extract(&reaches).empty());
  EXPECT_FALSE(reaches);
}

TEST(QTree, AsksTheOracleOncePerDistinctQuestion) {
  const std::vector<std::pair<Policy, RndReading>> trainings = {
      {Policy::kLrnd, RndReading::kFrontier}, {Policy::kHlrnd, RndReading::kFrontier},
      {Policy::kHeg, RndReading::kFrontier}, {Policy::kRnd, RndReading::kFrontier}, {Policy::kRnd, RndReading::kWalk}};
  for (const auto& [p, reading] : trainings) {
    SyntheticOracle oracle = Paper(10);
    QTreeOptions o;
    o.policy = p;
    o.rnd_reading = reading;
    o.seed = 7;
    QTree tree(&oracle, o);
    const TrainingResult r = tree.Train();
    int edges = 0;
    for (const Node& n : tree.nodes()) edges += static_cast<int>(n.edges.size());
    EXPECT_EQ(r.oracle_calls, edges) << PolicyName(p);
    EXPECT_EQ(oracle.computed_calls(), edges) << PolicyName(p);
    EXPECT_EQ(oracle.distinct_queries(), edges) << PolicyName(p);
  }
}

TEST(QTree, SteadyStateRootWeightFollowsEquationSeventeen) {
  // m obstacles before the target: Q(s_H, a*) = gamma^m r_T (the edge into T holds r_T)
  for (int n : {5, 10, 15}) {
    SyntheticOracle oracle = Paper(n);
    const ScenarioAnalysis exact = AnalyzeExhaustive(&oracle);
    SyntheticOracle fresh = Paper(n);
    QTreeOptions o;
    o.policy = Policy::kHeg;
    o.seed = 1;
    o.beta = 1e-6;
    QTree tree(&fresh, o);
    const TrainingResult r = tree.Train();
    ASSERT_TRUE(r.converged) << n;
    ASSERT_EQ(r.sequence, exact.optimal) << n;
    double root_q = -1e9;
    for (const Edge& e : tree.nodes()[0].edges) root_q = std::max(root_q, e.q);
    const int m = exact.optimal_level - 1;
    const double expected = std::pow(0.9, m) * 100.0;
    EXPECT_NEAR(root_q, expected, 0.01 * expected) << "N = " << n;
  }
}

TEST(QTree, SameSeedSameTraining) {
  for (Policy p : {Policy::kLrnd, Policy::kHeg}) {
    SyntheticOracle a = Paper(15), b = Paper(15);
    QTreeOptions o;
    o.policy = p;
    o.seed = 42;
    QTree ta(&a, o), tb(&b, o);
    const TrainingResult ra = ta.Train(), rb = tb.Train();
    EXPECT_EQ(ra.sequence, rb.sequence);
    EXPECT_EQ(ra.episodes, rb.episodes);
    EXPECT_EQ(ra.oracle_calls, rb.oracle_calls);
    EXPECT_EQ(ra.qbar, rb.qbar);
  }
}

// The statistical claim: every learning policy finds the unique optimum in >= 49 of 50
// seeds on each paper-shaped scenario; RND finds it less often on N = 5.
class PaperShaped : public ::testing::TestWithParam<int> {};

TEST_P(PaperShaped, LearningPoliciesFindTheOptimum) {
  const int n = GetParam();
  SyntheticOracle proto = Paper(n);
  const ScenarioAnalysis exact = AnalyzeExhaustive(&proto);
  const std::vector<BenchRun> runs = RunBench(
      [&] { return std::make_unique<SyntheticOracle>(proto); },
      {Policy::kLrnd, Policy::kHlrnd, Policy::kHeg}, 50, QTreeOptions{}, exact.optimal_level, 2);
  ASSERT_EQ(runs.size(), 150u);
  const std::vector<PolicySummary> summary = Summarize(runs);
  // one summary per policy trained, in the order asked: none may be missing
  ASSERT_EQ(summary.size(), 3u);
  EXPECT_EQ(summary[0].policy, Policy::kLrnd);
  EXPECT_EQ(summary[1].policy, Policy::kHlrnd);
  EXPECT_EQ(summary[2].policy, Policy::kHeg);
  for (const PolicySummary& s : summary) {
    EXPECT_GE(s.optimal_share * 50, 49.0) << PolicyName(s.policy) << " on N = " << n;
    ::testing::Test::RecordProperty(std::string(PolicyName(s.policy)) + "_optimal_share",
                                    std::to_string(s.optimal_share));
  }
}

INSTANTIATE_TEST_SUITE_P(Synthetic, PaperShaped, ::testing::Values(5, 10, 15));

TEST(QTree, RandomPolicyFindsTheOptimumLessOften) {
  SyntheticOracle proto = Paper(5);
  const ScenarioAnalysis exact = AnalyzeExhaustive(&proto);
  const std::vector<BenchRun> runs =
      RunBench([&] { return std::make_unique<SyntheticOracle>(proto); },
               {Policy::kRnd, Policy::kHeg}, 50, QTreeOptions{}, exact.optimal_level, 2);
  const std::vector<PolicySummary> s = Summarize(runs);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].policy, Policy::kRnd);
  std::printf("RND finds the optimum of paper_n5 in %.0f%% of 50 seeds\n", 100 * s[0].optimal_share);
  ::testing::Test::RecordProperty("rnd_optimal_share", std::to_string(s[0].optimal_share));
  EXPECT_LT(s[0].optimal_share, s[1].optimal_share);
  EXPECT_GT(s[0].optimal_share, 0.0);  // but it does find it sometimes
  // every RND run reaches the target (the walk always ends at a feasible sequence here)
  int rnd_runs = 0;
  for (const BenchRun& r : runs) {
    if (r.policy == Policy::kRnd) {
      EXPECT_TRUE(r.result.found) << r.seed;
      ++rnd_runs;
    }
  }
  EXPECT_EQ(rnd_runs, 50);
}

// The two readings of RND's "Breadth First Search ... randomly choosing actions" on paper_n5's
// tree (O1, then O2 or O5, then O3 or O5, then the target or O5): a walk among the allowed moves
// is optimal 1 time in 8; expanding a random frontier node in full about half of the time
// (0.51 by enumeration), against the paper's 60 %.
TEST(QTree, RndReadingsFindTheOptimumAsTheirOddsSay) {
  SyntheticOracle proto = Paper(5);
  const ScenarioAnalysis exact = AnalyzeExhaustive(&proto);
  ASSERT_EQ(exact.optimal_level, 4);
  for (RndReading reading : {RndReading::kFrontier, RndReading::kWalk}) {
    QTreeOptions o;
    o.policy = Policy::kRnd;
    o.rnd_reading = reading;
    const std::vector<BenchRun> runs =
        RunBench([&] { return std::make_unique<SyntheticOracle>(proto); }, {Policy::kRnd}, 400, o,
                 exact.optimal_level, 2);
    int optimal = 0, episodes = 0;
    for (const BenchRun& r : runs) {
      ASSERT_TRUE(r.result.found) << r.seed;
      EXPECT_GE(static_cast<int>(r.result.sequence.size()), 4);
      optimal += static_cast<int>(r.result.sequence.size()) == 4;
      episodes += r.result.episodes;
    }
    const double share = optimal / 400.0;
    if (reading == RndReading::kFrontier) {
      EXPECT_GT(share, 0.43);
      EXPECT_LT(share, 0.59);
      EXPECT_GT(episodes, 400 * 3);  // a node expanded per episode: the root, O1, ... at least 4 for the optimum
    } else {
      EXPECT_GT(share, 0.08);
      EXPECT_LT(share, 0.18);
      EXPECT_EQ(episodes, 400);  // one walk reaches the target on this tree
    }
  }
}

TEST(QTree, ResultsDoNotDependOnThreadCount) {
  SyntheticOracle proto = Paper(10);
  const ScenarioAnalysis exact = AnalyzeExhaustive(&proto);
  auto make = [&] { return std::make_unique<SyntheticOracle>(proto); };
  const std::vector<Policy> policies = {Policy::kHeg, Policy::kBheg, Policy::kSearch};
  const auto one = RunBench(make, policies, 8, QTreeOptions{}, exact.optimal_level, 1);
  const auto two = RunBench(make, policies, 8, QTreeOptions{}, exact.optimal_level, 2);
  EXPECT_EQ(FormatCsv(one), FormatCsv(two));
}

// Beyond the paper: on generated problems with many routes, where H-eps-greedy mostly settles
// on a longer sequence, the blocker-informed policy finds the optimum in at least 95 % of the
// seeds and asks the oracle less.
TEST(QTree, BlockerInformedPolicyFindsGeneratedOptima) {
  for (const auto& [objects, level, seed] : std::vector<std::tuple<int, int, uint64_t>>{{15, 6, 1}, {20, 6, 2}}) {
    const SyntheticProblem p = GenerateSynthetic(objects, level, seed);
    const SyntheticOracle proto = OracleOf(p);
    const std::vector<BenchRun> runs =
        RunBench([&] { return std::make_unique<SyntheticOracle>(proto); }, {Policy::kHeg, Policy::kBheg}, 20,
                 QTreeOptions{}, level, 2);
    const std::vector<PolicySummary> s = Summarize(runs);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[1].policy, Policy::kBheg);
    EXPECT_GE(s[1].optimal_share, 0.95) << objects;
    EXPECT_LT(s[1].oracle_calls.mean, s[0].oracle_calls.mean) << objects;
    EXPECT_GT(s[1].optimal_share, s[0].optimal_share) << objects;
    ::testing::Test::RecordProperty("heg_optimal_share_" + std::to_string(objects), std::to_string(s[0].optimal_share));
  }
}

TEST(QTree, SearchIsNotAQTreePolicy) {
  SyntheticOracle oracle = Tiny();
  QTreeOptions o;
  o.policy = Policy::kSearch;
  EXPECT_THROW(QTree(&oracle, o), InputError);
  EXPECT_EQ(ParsePolicy("bheg"), Policy::kBheg);
  EXPECT_EQ(ParsePolicy("search"), Policy::kSearch);
}

}  // namespace
}  // namespace qtree::taskplan
