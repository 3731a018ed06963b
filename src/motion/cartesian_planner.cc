// Cartesian planning with OMPL.
#include "motion/cartesian_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>

#include "common/rng.h"
#include "control/geometry.h"
#include "motion/grasp.h"

namespace qtree::motion {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// A uniform sampler that draws from our own seeded generator (OMPL's global one would make
// answers depend on how many plans ran before).
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint64_t seed, Eigen::Vector3d lo, Eigen::Vector3d hi)
      : ob::StateSampler(space), rng_(seed), lo_(lo), hi_(hi) {}
  void sampleUniform(ob::State* state) override {
    auto* s = state->as<ob::CompoundState>();
    double* v = s->as<ob::RealVectorStateSpace::StateType>(0)->values;
    for (int k = 0; k < 3; ++k) v[k] = rng_.Uniform(lo_[k], hi_[k]);
    s->as<ob::SO2StateSpace::StateType>(1)->value = rng_.Uniform(-M_PI, M_PI);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* s = state->as<ob::CompoundState>();
    const auto* n = near->as<ob::CompoundState>();
    double* v = s->as<ob::RealVectorStateSpace::StateType>(0)->values;
    const double* c = n->as<ob::RealVectorStateSpace::StateType>(0)->values;
    for (int k = 0; k < 3; ++k) v[k] = std::clamp(c[k] + rng_.Uniform(-distance, distance), lo_[k], hi_[k]);
    s->as<ob::SO2StateSpace::StateType>(1)->value =
        WrapAngle(n->as<ob::SO2StateSpace::StateType>(1)->value + rng_.Uniform(-distance, distance));
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    sampleUniformNear(state, mean, stdDev);
  }

 private:
  Rng rng_;
  Eigen::Vector3d lo_, hi_;
};

ToolState FromOmpl(const ob::State* state) {
  const auto* s = state->as<ob::CompoundState>();
  const double* v = s->as<ob::RealVectorStateSpace::StateType>(0)->values;
  return ToolState{Eigen::Vector3d(v[0], v[1], v[2]), s->as<ob::SO2StateSpace::StateType>(1)->value};
}

void ToOmpl(const ToolState& t, ob::State* state) {
  auto* s = state->as<ob::CompoundState>();
  double* v = s->as<ob::RealVectorStateSpace::StateType>(0)->values;
  for (int k = 0; k < 3; ++k) v[k] = t.p[k];
  s->as<ob::SO2StateSpace::StateType>(1)->value = WrapAngle(t.yaw);
}

}  // namespace

const char* PlanStatusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kStartInvalid: return "start_invalid";
    case PlanStatus::kGoalInvalid: return "goal_invalid";
    case PlanStatus::kNoPath: return "no_path";
  }
  return "?";
}

HandVolume HandVolume::AtTheObject() const {
  HandVolume v = *this;
  v.hand_front = std::min(hand_front, grasp_reach - hand_radius);
  v.near_object = true;
  return v;
}

double HandVolume::Front() const {
  if (parts.empty()) return hand_front + hand_radius;
  double front = 0.0;
  for (const sim::HandPart& h : parts) front = std::max({front, h.a[0] + h.radius, h.b[0] + h.radius});
  return front;
}

double HandVolume::Back() const {
  if (parts.empty()) return hand_back;
  double back = 0.0;
  for (const sim::HandPart& h : parts) {
    if (!h.finger) back = std::max({back, -h.a[0], -h.b[0]});
  }
  return back;
}

double HandVolume::HalfWidth() const {
  if (parts.empty()) return hand_radius;
  double half = 0.0;
  for (const sim::HandPart& h : parts) half = std::max({half, std::abs(h.a[1]) + h.radius, std::abs(h.b[1]) + h.radius});
  return half;
}

HandVolume PlannerHand(const sim::World& world) {
  HandVolume v;
  const scene::ArmDescription::PlannerHandFigures& f = world.arm().planner_hand;
  if (f.stated) {
    v.hand_radius = f.radius;
    v.hand_front = f.front;
    v.grasp_reach = f.grasp_reach;
    v.hand_back = f.back;
    v.wrist_radius = f.wrist_radius;
    v.wrist_back = f.wrist_back;
  } else {
    v.parts = world.hand_parts();
  }
  return v;
}

CartesianPlanner::CartesianPlanner(std::vector<sim::ObstacleShape> obstacles, PlannerOptions options)
    : obstacles_(std::move(obstacles)), options_(options) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

std::optional<std::string> CartesianPlanner::Collides(const ToolState& s, const HandVolume& v) const {
  const Eigen::Vector3d z(std::cos(s.yaw), std::sin(s.yaw), 0.0);
  struct Capsule {
    Eigen::Vector3d a, b;
    double r;
    bool carried = false;
  };
  std::vector<Capsule> parts;
  if (v.parts.empty()) {
    parts = {{s.p + v.hand_front * z, s.p - v.hand_back * z, v.hand_radius},
             {s.p - v.hand_back * z, s.p - v.wrist_back * z, v.wrist_radius}};
  } else {
    const Eigen::Vector3d left(-z.y(), z.x(), 0.0), up = Eigen::Vector3d::UnitZ();
    auto at = [&](const std::array<double, 3>& x) { return Eigen::Vector3d(s.p + x[0] * z + x[1] * left + x[2] * up); };
    for (const sim::HandPart& h : v.parts) {
      if (!(v.near_object && h.finger)) parts.push_back({at(h.a), at(h.b), h.radius});
    }
  }
  // the carried object's bottom 2 cm are left out so that it may be set down on the table
  constexpr double kLeftOut = 0.02;
  if (v.carrying) {
    parts.push_back({s.p - Eigen::Vector3d(0, 0, std::max(0.0, v.object_below - v.object_radius - kLeftOut)),
                     s.p + Eigen::Vector3d(0, 0, v.object_above - v.object_radius), v.object_radius, true});
  }
  for (const Capsule& c : parts) {
    for (const sim::ObstacleShape& o : obstacles_) {
      // a plane (the table) meets the upright carried object at its base, not where the
      // capsule's round end would be: an object lower than its footprint is wide has a
      // capsule reaching below its base
      const double distance = c.carried && o.kind == sim::ObstacleShape::Kind::kPlane
                                  ? s.p.z() - v.object_below + kLeftOut - o.height
                                  : control::CapsuleObstacle(c.a, c.b, c.r, o).distance;
      if (distance < options_.clearance) return o.name;
    }
  }
  return std::nullopt;
}

bool CartesianPlanner::SegmentValid(const ToolState& a, const ToolState& b, const HandVolume& v) const {
  const double dyaw = WrapAngle(b.yaw - a.yaw);
  const int n = std::max(1, static_cast<int>(std::ceil(std::max((b.p - a.p).norm() / 0.005,
                                                                std::abs(dyaw) / 0.05))));
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    if (Collides(ToolState{a.p + u * (b.p - a.p), a.yaw + u * dyaw}, v)) return false;
  }
  return true;
}

PlanResult CartesianPlanner::Plan(const ToolState& start, const ToolState& goal,
                                  const HandVolume& volume) const {
  PlanResult result;
  if (auto hit = Collides(start, volume)) {
    result.status = PlanStatus::kStartInvalid;
    result.blocking = *hit;
    return result;
  }
  if (auto hit = Collides(goal, volume)) {
    result.status = PlanStatus::kGoalInvalid;
    result.blocking = *hit;
    return result;
  }
  if (SegmentValid(start, goal, volume)) {
    result.status = PlanStatus::kOk;
    result.waypoints = {start, goal};
    return result;
  }
  // R^3 x SO(2), yaw weighted like 0.1 m per rad
  auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int k = 0; k < 3; ++k) {
    bounds.setLow(k, options_.lo[k]);
    bounds.setHigh(k, options_.hi[k]);
  }
  r3->setBounds(bounds);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(r3, 1.0);
  space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.1);
  const uint64_t seed = options_.seed;
  const Eigen::Vector3d lo = options_.lo, hi = options_.hi;
  space->setStateSamplerAllocator([seed, lo, hi](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, seed, lo, hi);
  });
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker(
      [&](const ob::State* s) { return !Collides(FromOmpl(s), volume).has_value(); });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(0.005);
  auto planner = std::make_shared<og::RRTConnect>(setup.getSpaceInformation());
  planner->setRange(options_.range);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  setup.setPlanner(planner);
  ob::ScopedState<> s0(space), s1(space);
  ToOmpl(start, s0.get());
  ToOmpl(goal, s1.get());
  setup.setStartAndGoalStates(s0, s1);
  setup.setup();
  int iterations = 0;
  const int budget = options_.max_iterations;
  const ob::PlannerStatus status =
      setup.solve(ob::PlannerTerminationCondition([&] { return ++iterations > budget; }));
  result.iterations = iterations;
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = PlanStatus::kNoPath;
    return result;
  }
  std::vector<ToolState> raw;
  for (const ob::State* s : setup.getSolutionPath().getStates()) raw.push_back(FromOmpl(s));
  raw.front() = start;
  raw.back() = goal;
  // greedy shortcut: from each kept waypoint, jump to the farthest one reachable in a line
  result.waypoints.push_back(raw.front());
  size_t i = 0;
  while (i + 1 < raw.size()) {
    size_t j = raw.size() - 1;
    while (j > i + 1 && !SegmentValid(raw[i], raw[j], volume)) --j;
    result.waypoints.push_back(raw[j]);
    i = j;
  }
  result.status = PlanStatus::kOk;
  return result;
}

}  // namespace qtree::motion
