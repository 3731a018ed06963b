// Mapping where an arm takes a side grasp.
#include "control/arm_reach.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/rng.h"

namespace qtree::control {

Eigen::Matrix3d SideGraspRotation(double yaw) {
  Eigen::Matrix3d R;
  R.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);   // approach
  R.col(1) = Eigen::Vector3d::UnitZ();                              // up
  R.col(0) = R.col(1).cross(R.col(2));                              // the fingers' closing line
  return R;
}

PoseReach ReachPose(sim::ArmKinematics& kin, const StpikOptions& options, const sim::ArmVector& q0,
                    const PoseTarget& target, double table_z, double seconds) {
  sim::ObstacleShape table;
  table.kind = sim::ObstacleShape::Kind::kPlane;
  table.name = "table";
  table.height = table_z;
  Stpik stpik(&kin, options);
  stpik.SetObstacles({table});
  PoseReach r;
  r.q = q0;
  r.min_self_distance = r.min_table_distance = 1e9;
  const double dt = 1.0 / options.rate;
  const int steps = static_cast<int>(seconds * options.rate);
  const sim::ArmLimits& lim = kin.limits();
  for (int i = 0; i <= steps; ++i) {
    const StepResult s = stpik.Solve(r.q, target);
    r.position_error = s.position_error;
    r.orientation_error = s.orientation_error;
    r.min_self_distance = std::min(r.min_self_distance, s.min_self_distance);
    r.min_table_distance = std::min(r.min_table_distance, s.min_obstacle_distance);
    if (s.position_error < 0.001 && s.orientation_error < M_PI / 180.0) {
      r.end_self_distance = s.min_self_distance;
      r.end_table_distance = s.min_obstacle_distance;
      r.reached = true;
      break;
    }
    r.end_self_distance = s.min_self_distance;
    r.end_table_distance = s.min_obstacle_distance;
    r.q += dt * s.qdot;
  }
  char why[96] = "";
  if (!r.reached) {
    std::snprintf(why, sizeof why, "the tool stays %.1f mm and %.1f deg off", r.position_error * 1e3,
                  r.orientation_error * 180.0 / M_PI);
  } else if (r.min_self_distance < options.self_minimum) {
    std::snprintf(why, sizeof why, "the arm hits itself (%.1f mm)", r.min_self_distance * 1e3);
  } else if (r.min_table_distance < options.table_minimum) {
    std::snprintf(why, sizeof why, "the arm touches the table (%.1f mm)", r.min_table_distance * 1e3);
  } else {
    for (int k = 0; k < sim::kArmDof; ++k) {
      if (r.q[k] < lim.lo[k] || r.q[k] > lim.hi[k]) {
        std::snprintf(why, sizeof why, "joint %d leaves its range", k + 1);
        break;
      }
    }
  }
  r.why = why;
  if (!r.why.empty()) r.reached = false;
  return r;
}

namespace {

// The level side-grasp pose at distance `r` from the base axis (bearing 0) and height `h`,
// heading `heading`.
PoseTarget LevelAt(const Eigen::Vector3d& base, double r, double h, double heading) {
  PoseTarget t;
  t.p = base + Eigen::Vector3d(r, 0.0, h);
  t.R = SideGraspRotation(heading);
  return t;
}

// One heading's row at one height: the first distance reached from home (nearest home's, in
// steps of 2 `step` either way), then the walks out and in.
sim::ReachBand::Row Walk(sim::ArmKinematics& kin, const StpikOptions& options, const Eigen::Vector3d& base,
                         double r_home, double h, double heading, double step) {
  sim::ReachBand::Row row;
  row.height = h;
  row.heading = heading;
  sim::ArmVector q_start = kin.home();
  double r_start = -1.0;
  for (int k = 0; k <= 60 && r_start < 0.0; ++k) {
    const double r = r_home + (k % 2 == 0 ? 1.0 : -1.0) * ((k + 1) / 2) * 2.0 * step;
    if (r <= 0.05) continue;
    const PoseReach p = ReachPose(kin, options, kin.home(), LevelAt(base, r, h, heading), base.z());
    if (p.reached) {
      r_start = r;
      q_start = p.q;
    }
  }
  if (r_start < 0.0) {
    row.lo = 1.0;
    row.hi = 0.0;
    row.stop_out = row.stop_in = "no level pose at this height is reached from home";
    return row;
  }
  for (const double dir : {1.0, -1.0}) {
    sim::ArmVector q = q_start;
    double r = r_start;
    std::string stop;
    while (r + dir * step > 0.05 && r + dir * step < 2.0) {
      const PoseReach p = ReachPose(kin, options, q, LevelAt(base, r + dir * step, h, heading), base.z(), 2.0);
      if (!p.reached) {
        stop = p.why;
        break;
      }
      q = p.q;
      r += dir * step;
    }
    (dir > 0 ? row.hi : row.lo) = r;
    (dir > 0 ? row.stop_out : row.stop_in) = stop;
  }
  return row;
}

}  // namespace

sim::ReachBand MapSideGraspBand(sim::ArmKinematics& kin, const std::vector<double>& heights,
                                const std::vector<double>& headings, double step) {
  StpikOptions options;
  options.rate = 250.0;
  options.limit_speed = false;
  // the base: the body the first link hangs from; home's distance from its axis
  kin.SetQ(kin.home());
  const Eigen::Vector3d tool_home = kin.ToolPosition();
  const Eigen::Vector3d base = kin.BasePosition();
  const double r_home = std::hypot(tool_home.x() - base.x(), tool_home.y() - base.y());
  sim::ReachBand band;
  band.lo = -1e9;
  band.hi = 1e9;
  for (double h : heights) {
    for (size_t k = 0; k < headings.size(); ++k) {
      band.rows.push_back(Walk(kin, options, base, r_home, h, headings[k], step));
      if (k != 0) continue;
      // the band: the first heading's (the radial approach, taken first)
      band.lo = std::max(band.lo, band.rows.back().lo);
      band.hi = std::min(band.hi, band.rows.back().hi);
    }
  }
  if (heights.empty() || headings.empty()) {
    band.lo = 1.0;
    band.hi = 0.0;
  }
  return band;
}

namespace {

// How many of the trial moves the STPIK (the planner's options) tracks from `home`: over to
// above the grasp at home's height, then down to it.
int TrackedTrials(sim::ArmKinematics& kin, const sim::ArmVector& home, double out) {
  const sim::ArmVector was = kin.home();
  kin.SetHome(home);
  kin.SetQ(home);
  const Eigen::Vector3d p0 = kin.ToolPosition(), base = kin.BasePosition();
  const Eigen::Matrix3d R0 = kin.ToolRotation();
  sim::ObstacleShape table;
  table.kind = sim::ObstacleShape::Kind::kPlane;
  table.name = "table";
  table.height = base.z();
  Stpik stpik(&kin, StpikOptions{});
  stpik.SetObstacles({table});
  int tracked = 0;
  for (double h : kHomeTrialHeights) {
    for (double bearing : kHomeTrialBearings) {
      for (double dr : kHomeTrialDistances) {
        const double r = out + dr;
        const Eigen::Vector3d p(base.x() + r * std::cos(bearing), base.y() + r * std::sin(bearing), base.z() + h);
        const Eigen::Matrix3d R = SideGraspRotation(bearing);
        const Eigen::Vector3d above(p.x(), p.y(), p0.z());
        const TrackResult over = Check(stpik, home, CartesianPath::Line(p0, R0, above, R));
        if (!over.ok()) continue;
        tracked += Check(stpik, over.q.back(), CartesianPath::Line(above, R, p, R)).ok();
      }
    }
  }
  kin.SetHome(was);
  return tracked;
}

}  // namespace

std::vector<LevelHome> FindLevelHomes(sim::ArmKinematics& kin, double out, double up, uint64_t seed, int tries,
                                      size_t keep, int* level) {
  StpikOptions options;
  options.rate = 250.0;
  options.limit_speed = false;
  options.k_posture = 0.0;
  const sim::ArmLimits& lim = kin.limits();
  kin.SetQ(kin.home());
  const Eigen::Vector3d base = kin.BasePosition();
  Rng rng(seed);
  std::vector<LevelHome> found;
  for (int t = 0; t < tries; ++t) {
    sim::ArmVector q0 = sim::ArmVector::Zero();
    for (int k = 0; k < kin.dof(); ++k) {
      // inside the middle 80 % of the range: a start at a limit holds its joint there
      const double lo = std::max(lim.lo[k], -M_PI), hi = std::min(lim.hi[k], M_PI);
      q0[k] = rng.Uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
    }
    const double heading = kSideGraspHeadings[static_cast<size_t>(t) % kSideGraspHeadings.size()];
    const PoseReach p = ReachPose(kin, options, q0, LevelAt(base, out, up, heading), base.z());
    if (!p.reached || p.end_self_distance < options.self_threshold ||
        p.end_table_distance < options.obstacle_threshold) {
      continue;
    }
    LevelHome h;
    h.q = p.q;
    h.heading = heading;
    h.margin = 1.0;
    for (int k = 0; k < kin.dof(); ++k) {
      h.margin = std::min(h.margin, std::min(p.q[k] - lim.lo[k], lim.hi[k] - p.q[k]) / (lim.hi[k] - lim.lo[k]));
    }
    kin.SetQ(p.q);
    const Eigen::MatrixXd jac = kin.ToolJacobian().leftCols(kin.dof());
    h.smallest_singular = Eigen::JacobiSVD<Eigen::MatrixXd>(jac).singularValues().minCoeff();
    h.self_distance = p.end_self_distance;
    h.table_distance = p.end_table_distance;
    found.push_back(h);
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const LevelHome& a, const LevelHome& b) { return a.margin > b.margin; });
  if (level) *level = static_cast<int>(found.size());
  if (found.size() > keep) found.resize(keep);
  for (LevelHome& h : found) h.lines_tracked = TrackedTrials(kin, h.q, out);
  std::stable_sort(found.begin(), found.end(),
                   [](const LevelHome& a, const LevelHome& b) { return a.lines_tracked > b.lines_tracked; });
  return found;
}

}  // namespace qtree::control
