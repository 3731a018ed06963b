// Benchmark: one STPIK hierarchy solve (7 joints, every task kind, the objects of scenario 3).
#include <benchmark/benchmark.h>

#include "control/stpik.h"
#include "scene/scene_loader.h"

namespace {

void BM_StpikSolve(benchmark::State& state) {
  const auto scene = qtree::scene::LoadScene(std::string(QTREE_DATA_DIR) + "/scenes/arc_n15.yaml");
  qtree::sim::World world(scene);
  qtree::sim::ArmKinematics kin(world);
  qtree::control::Stpik stpik(&kin, qtree::control::StpikOptions{});
  const auto obstacles = qtree::sim::ArmKinematics::Obstacles(world);
  stpik.SetObstacles(obstacles);
  kin.SetQ(kin.home());
  qtree::control::PoseTarget target;
  target.p = kin.ToolPosition() + Eigen::Vector3d(0.05, 0.02, -0.03);
  target.R = kin.ToolRotation();
  qtree::sim::ArmVector q = kin.home();
  q[3] = kin.limits().lo[3] + 0.05;  // a joint-limit task active too
  for (auto _ : state) benchmark::DoNotOptimize(stpik.Solve(q, target).qdot[0]);
  state.counters["obstacles"] = static_cast<double>(obstacles.size());
  state.counters["solves_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StpikSolve)->MinTime(2.0);

// The worst case: 16 obstacles crowding the arm, each within reach of the clearance tasks.
void BM_StpikSolveCrowded(benchmark::State& state) {
  const auto scene = qtree::scene::LoadScene(std::string(QTREE_DATA_DIR) + "/scenes/arc_n15.yaml");
  qtree::sim::World world(scene);
  qtree::sim::ArmKinematics kin(world);
  qtree::control::Stpik stpik(&kin, qtree::control::StpikOptions{});
  kin.SetQ(kin.home());
  std::vector<qtree::sim::ObstacleShape> obstacles;
  const auto& caps = kin.capsules();
  for (int i = 0; i < 16; ++i) {
    const auto& c = caps[i % caps.size()];
    Eigen::Vector3d a, b;
    kin.CapsuleWorld(c, &a, &b);
    qtree::sim::ObstacleShape o;
    o.name = "crowd_" + std::to_string(i);
    o.radius = 0.02;
    const Eigen::Vector3d side = (b - a).cross(Eigen::Vector3d::UnitZ()).normalized();
    o.a_W = 0.5 * (a + b) + (c.radius + 0.045 + 0.005 * (i % 3)) * side + Eigen::Vector3d(0, 0, -0.05);
    o.b_W = o.a_W + Eigen::Vector3d(0, 0, 0.1);
    obstacles.push_back(o);
  }
  stpik.SetObstacles(obstacles);
  qtree::control::PoseTarget target;
  target.p = kin.ToolPosition() + Eigen::Vector3d(0.05, 0.02, -0.03);
  target.R = kin.ToolRotation();
  qtree::sim::ArmVector q = kin.home();
  q[3] = kin.limits().lo[3] + 0.05;
  size_t active = 0;
  for (auto _ : state) {
    const auto r = stpik.Solve(q, target);
    active = r.active.distances.size() + r.active.joints.size();
    benchmark::DoNotOptimize(r.qdot[0]);
  }
  state.counters["active_set_tasks"] = static_cast<double>(active);
  state.counters["solves_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StpikSolveCrowded)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
