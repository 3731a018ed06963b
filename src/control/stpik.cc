// Set-based task-priority inverse kinematics.
#include "control/stpik.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "common/error.h"
#include "common/yaml_reader.h"

namespace qtree::control {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr int kMaxActivationRounds = 4;
}  // namespace

void StpikOptions::Validate() const {
  auto positive = [](double x, const char* name) {
    if (!(x > 0.0) || !std::isfinite(x)) {
      throw InputError(std::string("STPIK option ") + name + ": expected a positive number");
    }
  };
  positive(rate, "rate");
  positive(k_position, "k_position");
  positive(k_orientation, "k_orientation");
  positive(k_set, "k_set");
  positive(joint_margin, "joint_margin");
  positive(continuous_range, "continuous_range");
  positive(self_threshold, "self_threshold");
  positive(obstacle_threshold, "obstacle_threshold");
  positive(table_threshold, "table_threshold");
  positive(singular_threshold, "singular_threshold");
  positive(damping_max, "damping_max");
  positive(position_tolerance, "position_tolerance");
  positive(orientation_tolerance, "orientation_tolerance");
  positive(path_position_tolerance, "path_position_tolerance");
  positive(path_orientation_tolerance, "path_orientation_tolerance");
  if (!(k_posture >= 0.0)) throw InputError("STPIK option k_posture: expected >= 0");
  if (!(settle_time >= 0.0)) throw InputError("STPIK option settle_time: expected >= 0");
  if (!(self_minimum >= 0.0 && self_minimum < self_threshold)) {
    throw InputError("STPIK option self_minimum: expected 0 <= self_minimum < self_threshold");
  }
  if (!(obstacle_minimum >= 0.0 && obstacle_minimum < obstacle_threshold)) {
    throw InputError(
        "STPIK option obstacle_minimum: expected 0 <= obstacle_minimum < obstacle_threshold");
  }
  if (k_set / rate >= 1.0 || k_position / rate >= 1.0 || k_orientation / rate >= 1.0) {
    throw InputError("STPIK options: every gain must be below the control rate (stable steps)");
  }
}

namespace {

// Reads each field StpikOptions::Fields lists from a YAML map: numbers and flags.
struct FieldReader {
  StpikOptions* o;
  MapReader* r;
  template <class T>
  void operator()(const char* key, T StpikOptions::*member, const char* /*help*/) {
    T& field = o->*member;
    if constexpr (std::is_same_v<T, bool>) {
      field = r->Bool(key, field);
    } else {
      field = r->Number(key, field, true);
    }
  }
};

}  // namespace

StpikOptions StpikOptions::FromYaml(const YAML::Node& node, const std::string& file) {
  ProblemList problems(file);
  MapReader r(node, "stpik", &problems);
  StpikOptions o;
  if (r.ok()) {
    // every field from its one list, by its type
    FieldReader read{&o, &r};
    StpikOptions::Fields(read);
    r.Finish();
  }
  problems.ThrowIfAny();
  try {
    o.Validate();
  } catch (const InputError& e) {
    int line, column;
    MarkOf(node, &line, &column);
    problems.Add(line, column, e.what());
    problems.ThrowIfAny();
  }
  return o;
}

std::string ActiveTasks::Describe() const {
  std::string out;
  for (int j : joints) out += (out.empty() ? "" : ", ") + ("joint_" + std::to_string(j + 1) + " limit");
  for (const DistancePair& d : distances) out += (out.empty() ? "" : ", ") + d.Name();
  return out.empty() ? "none" : out;
}

Eigen::MatrixXd DampedPinv(const Eigen::MatrixXd& a, double threshold, double damping_max) {
  // A+ = A^T U diag(1 / (s^2 + lambda^2)) U^T from the eigen decomposition A A^T = U S^2 U^T:
  // the same as the SVD form V diag(s / (s^2 + lambda^2)) U^T, and cheaper for few rows
  const Eigen::MatrixXd aat = a * a.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(aat);
  const Eigen::VectorXd s2 = eig.eigenvalues().cwiseMax(0.0);  // ascending
  // rank-deficient stacks (more rows than joints) have exact zeros: the smallest non-zero
  // singular value decides the damping
  const double smallest = std::sqrt(s2.size() > a.cols() ? s2[s2.size() - a.cols()] : s2[0]);
  // damping only near a singularity (Nakamura and Hanafusa's variable damping)
  double lambda2 = 0.0;
  if (smallest < threshold) {
    const double ratio = smallest / threshold;
    lambda2 = damping_max * damping_max * (1.0 - ratio * ratio);
  }
  Eigen::VectorXd inv(s2.size());
  for (int i = 0; i < s2.size(); ++i) {
    inv[i] = s2[i] + lambda2 > 1e-12 ? 1.0 / (s2[i] + lambda2) : 0.0;
  }
  const Eigen::MatrixXd& u = eig.eigenvectors();
  return a.transpose() * (u * inv.asDiagonal() * u.transpose());
}

Stpik::Stpik(sim::ArmKinematics* kinematics, StpikOptions options)
    : kin_(kinematics), options_(options) {
  options_.Validate();
  // self-hit pairs: links at least two apart in the chain; fingers (numbered past the last link)
  // only against the links before the wrist's last two (1-5 of 7)
  const auto& caps = kin_->capsules();
  const int fingers = kin_->dof() + 1;
  for (size_t i = 0; i < caps.size(); ++i) {
    for (size_t j = i + 1; j < caps.size(); ++j) {
      const int a = std::min(caps[i].link, caps[j].link), b = std::max(caps[i].link, caps[j].link);
      if (b == fingers && a == fingers) continue;
      if (b == fingers && a >= fingers - 2) continue;
      if (b - a < 2) continue;
      self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
}

bool ObstacleBound(const sim::ObstacleShape& o, Eigen::Vector3d* centre, double* radius) {
  switch (o.kind) {
    case sim::ObstacleShape::Kind::kPlane:
      return false;
    case sim::ObstacleShape::Kind::kBox:
      *centre = o.a_W;
      *radius = o.half.norm();
      return true;
    case sim::ObstacleShape::Kind::kCapsule:
      break;
  }
  *centre = 0.5 * (o.a_W + o.b_W);
  *radius = 0.5 * (o.b_W - o.a_W).norm() + o.radius;
  return true;
}

void Stpik::SetObstacles(std::vector<sim::ObstacleShape> obstacles, std::set<std::string> ignore) {
  obstacles_.clear();
  for (sim::ObstacleShape& o : obstacles) {
    if (ignore.count(o.name) == 0) obstacles_.push_back(std::move(o));
  }
}


void Stpik::CollectSetTasks(StepResult* result, std::vector<SetTask>* tasks) {
  CollectJointTasks(tasks);
  // world end points of every capsule
  const auto& caps = kin_->capsules();
  std::vector<Eigen::Vector3d> a(caps.size()), b(caps.size());
  for (size_t i = 0; i < caps.size(); ++i) kin_->CapsuleWorld(caps[i], &a[i], &b[i]);
  CollectSelfTasks(a, b, result, tasks);
  CollectClearanceTasks(a, b, result, tasks);
}

void Stpik::CollectJointTasks(std::vector<SetTask>* tasks) const {
  const sim::ArmVector& q = kin_->q();
  const sim::ArmLimits& lim = kin_->limits();
  const double horizon = kHorizon;
  // joint limits (soft range on the continuous joints)
  for (int k = 0; k < kin_->dof(); ++k) {
    const bool continuous = lim.hi[k] - lim.lo[k] > 4.0 * M_PI - 1e-3;
    const double lo = continuous ? -options_.continuous_range : lim.lo[k] + options_.joint_margin;
    const double hi = continuous ? options_.continuous_range : lim.hi[k] - options_.joint_margin;
    SetTask t;
    t.level = 0;
    t.joint = k;
    t.row.setZero();
    t.row[k] = 1.0;
    if (q[k] < lo + horizon) {
      t.value = q[k];
      t.threshold = lo;
      t.upper = false;
      tasks->push_back(t);
    } else if (q[k] > hi - horizon) {
      t.value = q[k];
      t.threshold = hi;
      t.upper = true;
      tasks->push_back(t);
    }
  }
}

void Stpik::CollectSelfTasks(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                             StepResult* result, std::vector<SetTask>* tasks) const {
  const auto& caps = kin_->capsules();
  const double horizon = kHorizon;
  // self-hit
  for (const auto& [i, j] : self_pairs_) {
    const Proximity p = CapsuleCapsule(a[i], b[i], caps[i].radius, a[j], b[j], caps[j].radius);
    result->min_self_distance = std::min(result->min_self_distance, p.distance);
    if (p.distance > options_.self_threshold + horizon) continue;
    SetTask t;
    t.level = 1;
    t.value = p.distance;
    t.threshold = options_.self_threshold;
    t.upper = false;
    t.row = p.normal.transpose() *
            (kin_->PointJacobian(caps[i].body, p.p1) - kin_->PointJacobian(caps[j].body, p.p2));
    t.pair = {caps[i].name, caps[j].name};
    tasks->push_back(t);
  }
}

void Stpik::CollectClearanceTasks(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                                  StepResult* result, std::vector<SetTask>* tasks) const {
  const auto& caps = kin_->capsules();
  const double horizon = kHorizon;
  // clearance to objects and the table; bounding spheres skip the far pairs
  const double reach = ObstacleReach();
  for (size_t i = 0; i < caps.size(); ++i) {
    const Eigen::Vector3d centre = 0.5 * (a[i] + b[i]);
    const double cap_bound = 0.5 * (b[i] - a[i]).norm() + caps[i].radius;
    for (const sim::ObstacleShape& o : obstacles_) {
      Eigen::Vector3d o_centre;
      double o_bound = 0.0;
      if (ObstacleBound(o, &o_centre, &o_bound)) {
        const double lower = (centre - o_centre).norm() - cap_bound - o_bound;
        if (lower > reach) {
          if (lower < result->min_obstacle_distance) {
            result->min_obstacle_distance = lower;  // a lower bound of this pair's distance
            result->closest_obstacle = {caps[i].name, o.name};
          }
          continue;
        }
      }
      const Proximity p = CapsuleObstacle(a[i], b[i], caps[i].radius, o);
      const bool plane = o.kind == sim::ObstacleShape::Kind::kPlane;
      const double threshold = plane ? options_.table_threshold : options_.obstacle_threshold;
      // the judged clearance is relative to each kind's own minimum
      const double margin = p.distance - (plane ? options_.table_minimum : options_.obstacle_minimum);
      if (margin + options_.obstacle_minimum < result->min_obstacle_distance) {
        result->min_obstacle_distance = margin + options_.obstacle_minimum;
        result->closest_obstacle = {caps[i].name, o.name};
      }
      if (p.distance > threshold + horizon) continue;
      SetTask t;
      t.level = 1;
      t.value = p.distance;
      t.threshold = threshold;
      t.upper = false;
      t.row = p.normal.transpose() * kin_->PointJacobian(caps[i].body, p.p1);
      t.pair = {caps[i].name, o.name};
      tasks->push_back(t);
    }
  }
}

sim::ArmVector Stpik::SolveHierarchy(const std::vector<const SetTask*>& active,
                                     const Eigen::Matrix<double, 6, sim::kArmDof>& J_tool,
                                     const Eigen::Matrix<double, 6, 1>& xdot_tool,
                                     const sim::ArmVector& q) const {
  sim::ArmVector qdot = sim::ArmVector::Zero();
  Eigen::Matrix<double, sim::kArmDof, sim::kArmDof> N =
      Eigen::Matrix<double, sim::kArmDof, sim::kArmDof>::Identity();
  // one level of Eq. 6: qdot += (J N)^+ (xdot - J qdot), N -= (J N)^+ (J N)
  auto level = [&](const Eigen::MatrixXd& J, const Eigen::VectorXd& xdot) {
    const Eigen::MatrixXd JN = J * N;
    const Eigen::MatrixXd pinv = DampedPinv(JN, options_.singular_threshold, options_.damping_max);
    qdot += pinv * (xdot - J * qdot);
    N -= pinv * JN;
  };
  // the set-based levels: active tasks hold their thresholds as equality tasks
  for (int lv = 0; lv < 2; ++lv) {
    int rows = 0;
    for (const SetTask* t : active) rows += t->level == lv;
    if (rows == 0) continue;
    Eigen::MatrixXd J(rows, sim::kArmDof);
    Eigen::VectorXd xdot(rows);
    int r = 0;
    for (const SetTask* t : active) {
      if (t->level != lv) continue;
      J.row(r) = t->row;
      xdot[r] = options_.k_set * (t->threshold - t->value);
      ++r;
    }
    level(J, xdot);
  }
  if (options_.pose_one_level) {
    level(J_tool, xdot_tool);
  } else {
    level(J_tool.topRows<3>(), xdot_tool.head<3>());
    level(J_tool.bottomRows<3>(), xdot_tool.tail<3>());
  }
  level(Eigen::MatrixXd::Identity(sim::kArmDof, sim::kArmDof),
        options_.k_posture * (kin_->home() - q));
  return qdot;
}

StepResult Stpik::Solve(const sim::ArmVector& q, const PoseTarget& target) {
  StepResult result;
  kin_->SetQ(q);
  // equality tasks: tool position and orientation (axis-angle of R_d R^T)
  const Eigen::Vector3d p = kin_->ToolPosition();
  const Eigen::Matrix3d R = kin_->ToolRotation();
  const Eigen::Vector3d e_p = target.p - p;
  const Eigen::AngleAxisd e_aa(target.R * R.transpose());
  const Eigen::Vector3d e_o = e_aa.angle() * e_aa.axis();
  result.position_error = e_p.norm();
  result.orientation_error = std::abs(e_aa.angle());
  Eigen::Matrix<double, 6, 1> xdot;
  xdot.head<3>() = target.v + options_.k_position * e_p;
  xdot.tail<3>() = target.w + options_.k_orientation * e_o;
  const Eigen::Matrix<double, 6, sim::kArmDof> J = kin_->ToolJacobian();

  std::vector<SetTask> tasks;
  CollectSetTasks(&result, &tasks);
  // activation: a task joins the hierarchy when the solution without it would carry it past
  // its threshold (or it is already past); then the step is solved again
  const double dt = 1.0 / options_.rate;
  std::vector<const SetTask*> active;
  std::vector<bool> on(tasks.size(), false);
  sim::ArmVector qdot = SolveHierarchy(active, J, xdot, q);
  for (int round = 0; round < kMaxActivationRounds; ++round) {
    bool changed = false;
    for (size_t i = 0; i < tasks.size(); ++i) {
      if (on[i]) continue;
      const SetTask& t = tasks[i];
      const double next = t.value + dt * (t.row * qdot)(0, 0);
      const bool crosses = t.upper ? next > t.threshold : next < t.threshold;
      if (crosses) {
        on[i] = true;
        active.push_back(&t);
        changed = true;
      }
    }
    if (!changed) break;
    qdot = SolveHierarchy(active, J, xdot, q);
  }
  // respect the published joint speeds, keeping the direction
  if (options_.limit_speed) {
    double scale = 1.0;
    const sim::ArmVector& vmax = kin_->limits().max_speed;
    for (int k = 0; k < sim::kArmDof; ++k) scale = std::max(scale, std::abs(qdot[k]) / vmax[k]);
    qdot /= scale;
  }
  result.qdot = qdot;
  for (const SetTask* t : active) {
    if (t->level == 0) {
      result.active.joints.push_back(t->joint);
    } else {
      result.active.distances.push_back(t->pair);
    }
  }
  return result;
}

}  // namespace qtree::control
