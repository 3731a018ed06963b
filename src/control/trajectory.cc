// Cartesian paths.
#include "control/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace qtree::control {

namespace {

// Quintic time scaling s(u) on [0, 1] with zero velocity and acceleration at both ends.
double Smooth(double u) { return u * u * u * (10.0 + u * (-15.0 + 6.0 * u)); }
double SmoothRate(double u) { return 30.0 * u * u * (1.0 - u) * (1.0 - u); }

}  // namespace

CartesianPath::CartesianPath(std::vector<Waypoint> waypoints) : waypoints_(std::move(waypoints)) {
  for (size_t i = 1; i < waypoints_.size(); ++i) {
    if (!(waypoints_[i].t > waypoints_[i - 1].t)) {
      throw std::invalid_argument("CartesianPath: waypoint times must increase");
    }
  }
}

CartesianPath CartesianPath::Line(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                                  const Eigen::Vector3d& p1, const Eigen::Matrix3d& R1,
                                  double speed, double angular_speed) {
  const Eigen::Quaterniond q0(R0), q1(R1);
  const double angle = q0.angularDistance(q1);
  // the quintic's peak rate is 1.875 times its mean
  const double duration =
      std::max({0.2, 1.875 * (p1 - p0).norm() / speed, 1.875 * angle / angular_speed});
  return CartesianPath({Waypoint{0.0, p0, q0}, Waypoint{duration, p1, q1}});
}

PoseTarget CartesianPath::At(double t) const {
  PoseTarget target;
  if (waypoints_.empty()) return target;
  if (t <= waypoints_.front().t || waypoints_.size() == 1) {
    target.p = waypoints_.front().p;
    target.R = waypoints_.front().q.toRotationMatrix();
    return target;
  }
  if (t >= waypoints_.back().t) {
    target.p = waypoints_.back().p;
    target.R = waypoints_.back().q.toRotationMatrix();
    return target;
  }
  size_t i = 1;
  while (waypoints_[i].t < t) ++i;
  const Waypoint &a = waypoints_[i - 1], &b = waypoints_[i];
  const double T = b.t - a.t, u = (t - a.t) / T;
  const double s = Smooth(u), ds = SmoothRate(u) / T;
  target.p = a.p + s * (b.p - a.p);
  target.v = ds * (b.p - a.p);
  Eigen::Quaterniond qb = b.q;
  if (a.q.dot(qb) < 0.0) qb.coeffs() = -qb.coeffs();
  target.R = a.q.slerp(s, qb).toRotationMatrix();
  const Eigen::AngleAxisd delta(qb * a.q.inverse());
  target.w = ds * delta.angle() * delta.axis();
  return target;
}

}  // namespace qtree::control
