// Watching a move executed in MuJoCo, step by step: how the object sits in the hand, how hard
// MuJoCo's solver worked, and the frames kept for drawing.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "motion/relocation.h"
#include "sim/world.h"

namespace qtree::motion {

// How the object sits in the hand (the arm's hand body) from Start to Stop: the largest displacement of
// its centre and the largest turn of its axis in the hand's frame.
class GripMonitor {
 public:
  GripMonitor(const sim::World& world, const std::string& object)
      : hand_(world.BodyId(world.arm().hand)), object_(world.BodyId(object)) {}
  // `weld`: a weld holds the object too.
  void Start(const sim::World& w, bool weld) {
    Relative(w, &centre0_, &axis0_);
    on_ = true;
    figures_.measured = true;
    figures_.weld = weld;
  }
  void Stop() { on_ = false; }
  void OnStep(const sim::World& w) {
    if (!on_) return;
    Eigen::Vector3d centre, axis;
    Relative(w, &centre, &axis);
    figures_.slip = std::max(figures_.slip, (centre - centre0_).norm());
    const double turn = std::atan2(axis.cross(axis0_).norm(), axis.dot(axis0_)) * 180.0 / M_PI;
    figures_.tilt_deg = std::max(figures_.tilt_deg, turn);
  }
  const GripFigures& figures() const { return figures_; }

 private:
  // The object's centre and axis (its z) in the hand's frame.
  void Relative(const sim::World& w, Eigen::Vector3d* centre, Eigen::Vector3d* axis) const {
    const mjData* d = w.data();
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> hand(d->xmat + 9 * hand_);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> object(d->xmat + 9 * object_);
    const Eigen::Map<const Eigen::Vector3d> hand_pos(d->xpos + 3 * hand_), object_pos(d->xpos + 3 * object_);
    *centre = hand.transpose() * (object_pos - hand_pos);
    *axis = hand.transpose() * object.col(2);
  }
  int hand_, object_;
  bool on_ = false;
  Eigen::Vector3d centre0_ = Eigen::Vector3d::Zero(), axis0_ = Eigen::Vector3d::UnitZ();
  GripFigures figures_;
};

// MuJoCo's solver in every step of a run: the most iterations it took (its cap: the solver's and
// the no-slip pass's iterations) and the worst convergence it stopped at, the smaller of the last
// iteration's scaled improvement and gradient (its tolerance). A step without constraints counts
// no iteration.
class SolverWatch {
 public:
  void OnStep(const sim::World& w) {
    const mjModel* m = w.model();
    const mjData* d = w.data();
    iterations_ = std::max(iterations_, d->solver_iter);
    cap_ = std::max(cap_, m->opt.iterations + m->opt.noslip_iterations);
    tolerance_ = m->opt.tolerance;
    if (d->solver_iter > 0) {
      const mjSolverStat& last = d->solver[std::min(d->solver_iter, mjNSOLVER) - 1];
      residual_ = std::max(residual_, std::min(last.improvement, last.gradient));
    }
    seen_ = true;
  }
  void Into(Margins* m) const {
    if (!seen_) return;
    m->solver_iterations.Set(iterations_, cap_);
    m->solver_residual.Set(residual_, tolerance_);
  }

 private:
  bool seen_ = false;
  int iterations_ = 0, cap_ = 0;
  double residual_ = 0.0, tolerance_ = 0.0;
};

// Keeps the frames of a run (RelocationOptions::record_fps) in the scene world's coordinates:
// at the first step at or after each frame time k / fps, the coordinates the run's world has.
class Recorder {
 public:
  Recorder(double fps, const sim::World& scene_world, const sim::World& phys) : fps_(fps) {
    if (fps <= 0.0) return;
    for (const auto& [to, from] : scene_world.QposMap(phys)) {
      record_.qpos_index.push_back(to);
      from_.push_back(from);
    }
    record_.fps = fps;
    next_ = FrameAfter(phys.data()->time);
  }
  bool on() const { return fps_ > 0.0; }
  void OnStep(const sim::World& p) {
    const double t = p.data()->time;
    if (t + 1e-9 < static_cast<double>(next_) / fps_) return;
    record_.frames.push_back({t, phase, Values(p)});
    next_ = FrameAfter(t);
  }
  MotionRecord Finish(const sim::World& p) {
    record_.end = Values(p);
    return std::move(record_);
  }
  Phase phase = Phase::kApproach;

 private:
  // The first frame index whose time is after t.
  long FrameAfter(double t) const { return static_cast<long>(std::floor(t * fps_ + 1e-6)) + 1; }
  std::vector<float> Values(const sim::World& p) const {
    std::vector<float> v;
    v.reserve(from_.size());
    for (int i : from_) v.push_back(static_cast<float>(p.data()->qpos[i]));
    return v;
  }
  double fps_;
  long next_ = 0;
  std::vector<int> from_;  // the run's world's qpos addresses, in qpos_index's order
  MotionRecord record_;
};

}  // namespace qtree::motion
