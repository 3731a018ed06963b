// Cartesian end-effector paths: timed poses with interpolation and velocity feed-forward.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <vector>

#include "control/stpik.h"

namespace qtree::control {

// A timed pose of the tool centre.
struct Waypoint {
  double t = 0.0;  // s
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

// A piecewise path: linear in position, slerp in orientation, with a smooth (quintic) time
// scaling on each segment so that it starts and stops at rest.
class CartesianPath {
 public:
  CartesianPath() = default;
  explicit CartesianPath(std::vector<Waypoint> waypoints);

  // A straight segment from one pose to another; its duration follows from the speeds.
  static CartesianPath Line(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                            const Eigen::Vector3d& p1, const Eigen::Matrix3d& R1,
                            double speed = 0.1, double angular_speed = 0.5);

  double duration() const { return waypoints_.empty() ? 0.0 : waypoints_.back().t; }
  // The pose and velocity at time t (clamped to the path's ends).
  PoseTarget At(double t) const;
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }

 private:
  std::vector<Waypoint> waypoints_;
};

}  // namespace qtree::control
