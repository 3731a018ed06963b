// Running the hierarchy along a path.
#include "control/tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/format.h"
#include "sim/settle.h"

namespace qtree::control {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;


// Joint ranges, self-hits and clearance at one step; true (with the status) when one failed.
bool JudgeSafety(const StpikOptions& o, const StepResult& step, const sim::ArmVector& q,
                 const sim::ArmLimits& lim, TrackResult* r) {
  r->min_obstacle_distance = std::min(r->min_obstacle_distance, step.min_obstacle_distance);
  r->min_self_distance = std::min(r->min_self_distance, step.min_self_distance);
  for (int k = 0; k < sim::kArmDof; ++k) {
    if (q[k] < lim.lo[k] - 1e-9 || q[k] > lim.hi[k] + 1e-9) {
      r->status = TrackStatus::kJointLimit;
      r->reason = "joint_" + std::to_string(k + 1) + " left its range";
      return true;
    }
  }
  if (step.min_self_distance < o.self_minimum) {
    r->status = TrackStatus::kSelfCollision;
    r->reason = Format("links closer than %.1f mm", o.self_minimum * 1e3);
    return true;
  }
  if (step.min_obstacle_distance < o.obstacle_minimum) {
    r->status = TrackStatus::kCollision;
    r->held_by = {step.closest_obstacle.other};
    r->reason = step.closest_obstacle.Name() + Format(" clearance %.1f mm", step.min_obstacle_distance * 1e3);
    return true;
  }
  return false;
}

// The other ends of the active distance tasks, each once.
std::vector<std::string> HeldBy(const ActiveTasks& active) {
  std::vector<std::string> out;
  for (const DistancePair& d : active.distances) {
    if (std::find(out.begin(), out.end(), d.other) == out.end()) out.push_back(d.other);
  }
  return out;
}

// The end effector left its path or did not reach its end: the status, the errors (mm, deg,
// through `format`) and the set-based tasks that held it. Returns true (the run stops).
bool Lost(TrackStatus status, const char* format, const StepResult& step, TrackResult* r) {
  r->status = status;
  r->held_by = HeldBy(step.active);
  r->reason = Format(format, step.position_error * 1e3, step.orientation_error * kRadToDeg) +
              "active set-based tasks: " + step.active.Describe();
  return true;
}

// Common per-step bookkeeping; returns true when the run must stop.
bool Judge(const StpikOptions& o, const StepResult& step, const sim::ArmVector& q,
           const sim::ArmLimits& lim, double t, double duration, TrackResult* r) {
  r->time = t;
  r->final_position_error = step.position_error;
  r->final_orientation_error = step.orientation_error;
  if (JudgeSafety(o, step, q, lim, r)) return true;
  if (t <= duration) {
    r->max_position_error = std::max(r->max_position_error, step.position_error);
    r->max_orientation_error = std::max(r->max_orientation_error, step.orientation_error);
    if (step.position_error > o.path_position_tolerance ||
        step.orientation_error > o.path_orientation_tolerance * M_PI / 180.0) {
      return Lost(TrackStatus::kTrackingError, "path lost: %.1f mm, %.1f deg off; ", step, r);
    }
    return false;
  }
  if (step.position_error <= o.position_tolerance &&
      step.orientation_error <= o.orientation_tolerance * M_PI / 180.0) {
    r->status = TrackStatus::kOk;
    r->reason.clear();
    return true;
  }
  if (t > duration + o.settle_time) {
    return Lost(TrackStatus::kNotReached, "end pose not reached: residual %.2f mm, %.2f deg; ", step, r);
  }
  return false;
}

}  // namespace

const char* TrackStatusName(TrackStatus s) {
  switch (s) {
    case TrackStatus::kOk: return "ok";
    case TrackStatus::kJointLimit: return "joint_limit";
    case TrackStatus::kSelfCollision: return "self_collision";
    case TrackStatus::kCollision: return "collision";
    case TrackStatus::kTrackingError: return "tracking_error";
    case TrackStatus::kNotReached: return "not_reached";
    case TrackStatus::kContact: return "contact";
  }
  return "?";
}

void SweptVolume::Add(int step, const sim::ArmKinematics& kin) {
  const auto& caps = kin.capsules();
  const size_t window = static_cast<size_t>(step / kWindow);
  capsules = static_cast<int>(caps.size());
  if (boxes.size() < (window + 1) * caps.size()) boxes.resize((window + 1) * caps.size(), Eigen::AlignedBox3f());
  for (size_t c = 0; c < caps.size(); ++c) {
    Eigen::Vector3d a, b;
    kin.CapsuleWorld(caps[c], &a, &b);
    // as the clearance tasks bound a capsule, widened by a tenth of a millimetre for the floats
    const Eigen::Vector3d centre = 0.5 * (a + b);
    const double r = 0.5 * (b - a).norm() + caps[c].radius + 1e-4;
    Eigen::AlignedBox3f& box = boxes[window * caps.size() + c];
    box.extend((centre - Eigen::Vector3d::Constant(r)).cast<float>());
    box.extend((centre + Eigen::Vector3d::Constant(r)).cast<float>());
  }
}

double SweptVolume::LowerDistance(const Eigen::Vector3d& centre, double radius) const {
  const Eigen::Vector3f c = centre.cast<float>();
  double lowest = 1e9;
  for (const Eigen::AlignedBox3f& box : boxes) {
    if (!box.isEmpty()) lowest = std::min(lowest, static_cast<double>(box.exteriorDistance(c)));
  }
  return lowest - radius - 1e-4;  // the float rounding of the centre and the distance
}

TrackResult Check(Stpik& stpik, const sim::ArmVector& q0, const CartesianPath& path, SweptVolume* swept) {
  const StpikOptions& o = stpik.options();
  const double dt = 1.0 / o.rate;
  const sim::ArmLimits& lim = stpik.kinematics()->limits();
  TrackResult r;
  r.status = TrackStatus::kNotReached;
  sim::ArmVector q = q0;
  const int steps = static_cast<int>(std::ceil((path.duration() + o.settle_time) / dt)) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double t = i * dt;
    const StepResult step = stpik.Solve(q, path.At(t));
    if (swept != nullptr) swept->Add(i, *stpik.kinematics());
    r.q.push_back(q);
    if (Judge(o, step, q, lim, t, path.duration(), &r)) return r;
    q += dt * step.qdot;
  }
  return r;
}

TrackResult CheckJointLine(Stpik& stpik, const sim::ArmVector& q0, const sim::ArmVector& q1, double speed,
                           SweptVolume* swept) {
  const double dt = 1.0 / stpik.options().rate;
  const sim::ArmLimits& lim = stpik.kinematics()->limits();
  const double duration = (q1 - q0).cwiseAbs().maxCoeff() / speed;
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / dt)));
  TrackResult r;
  r.status = TrackStatus::kOk;
  for (int i = 0; i <= steps; ++i) {
    const sim::ArmVector q = q0 + (static_cast<double>(i) / steps) * (q1 - q0);
    stpik.kinematics()->SetQ(q);
    // a solve toward where the tool already is: its distances, no motion
    const PoseTarget here{stpik.kinematics()->ToolPosition(), stpik.kinematics()->ToolRotation()};
    const StepResult step = stpik.Solve(q, here);
    if (swept != nullptr) swept->Add(i, *stpik.kinematics());
    r.q.push_back(q);
    r.time = i * dt;
    if (JudgeSafety(stpik.options(), step, q, lim, &r)) return r;
  }
  return r;
}

TrackResult Track(Stpik& stpik, sim::World& world, const CartesianPath& path,
                  const std::vector<std::string>& allowed, bool stop_on_contact) {
  const StpikOptions& o = stpik.options();
  const double timestep = world.model()->opt.timestep;
  const int substeps = std::max(1, static_cast<int>(std::lround(1.0 / (o.rate * timestep))));
  const double dt = substeps * timestep;
  const sim::ArmLimits& lim = stpik.kinematics()->limits();
  const std::vector<double> kp = world.ArmServoGains(), damping = world.ArmDamping();
  TrackResult r;
  r.status = TrackStatus::kNotReached;
  const std::vector<double> q_start = world.ArmQ();
  sim::ArmVector q_ref = sim::ToArmVector(q_start);
  std::vector<double> command(q_start.size());
  const int steps = static_cast<int>(std::ceil((path.duration() + o.settle_time) / dt)) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double t = i * dt;
    const std::vector<double> q_meas = world.ArmQ();
    const sim::ArmVector q = sim::ToArmVector(q_meas);
    const StepResult step = stpik.Solve(q, path.At(t));
    r.q.push_back(q);
    if (Judge(o, step, q, lim, t, path.duration(), &r)) {
      if (!r.contacts.empty()) {
        r.status = TrackStatus::kContact;
        r.held_by = {r.contacts.front().substr(r.contacts.front().find('/') + 1)};
        r.reason = "the arm touched " + r.contacts.front();
      }
      return r;
    }
    // the servo target runs ahead by the damping's lag so that the joint moves at qdot
    q_ref += dt * step.qdot;
    for (size_t k = 0; k < command.size(); ++k) command[k] = q_ref[k] + damping[k] / kp[k] * step.qdot[k];
    world.SetArmTargets(command);
    world.Step(substeps);
    for (const sim::Contact& c : world.Contacts()) {
      const bool arm1 = world.arm().IsArmBody(c.body1), arm2 = world.arm().IsArmBody(c.body2);
      if (arm1 == arm2) continue;
      const std::string& other = arm1 ? c.body2 : c.body1;
      if (std::find(allowed.begin(), allowed.end(), other) != allowed.end()) continue;
      const std::string pair = (arm1 ? c.body1 : c.body2) + "/" + other;
      if (std::find(r.contacts.begin(), r.contacts.end(), pair) == r.contacts.end()) {
        r.contacts.push_back(pair);
      }
      if (stop_on_contact) {
        r.status = TrackStatus::kContact;
        r.held_by = {other};
        r.reason = "the arm touched " + other;
        return r;
      }
    }
  }
  return r;
}

}  // namespace qtree::control
