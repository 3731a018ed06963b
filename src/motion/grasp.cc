// Side grasps.
#include "motion/grasp.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "sim/width_profile.h"

namespace qtree::motion {

Eigen::Matrix3d SideGraspRotation(double yaw) {
  const Eigen::Vector3d z(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

namespace {

// The grasp height above the table for a heading: the default when the object's width there
// fits the hand, else the centre of the nearest band whose width fits, or the point of it nearest
// its centre that the fingers may take (at least 2 cm below the top and min_height above the
// table, as far as the object allows); negative when none.
double HeightByShape(const sim::World& world, const scene::SceneSpec& scene, const scene::ObjectSpec& object,
                     double yaw, double fallback, const GraspOptions& o, std::array<double, 2>* widths) {
  const Eigen::Vector2d across(-std::sin(yaw), std::cos(yaw));
  const std::vector<sim::WidthBand> bands = sim::WidthProfile(world, object.name, across);
  const double top = object.height - 0.02, bottom = std::min(o.min_height, top);
  double best = -1.0, best_distance = 1e9;
  for (const sim::WidthBand& b : bands) {
    if (widths != nullptr) {
      (*widths)[0] = std::min((*widths)[0], b.width);
      (*widths)[1] = std::max((*widths)[1], b.width);
    }
    if (b.width < o.min_width || b.width > o.max_width) continue;
    // the part of the band the fingers may take (a short box's one band reaches below min_height)
    const double lo = std::max(b.z0 - scene.table.height, bottom), hi = std::min(b.z1 - scene.table.height, top);
    if (lo > hi + 1e-9) continue;
    // the band holding the default wins outright; another is taken at its centre, or as near it
    // as the fingers may go
    const bool holds = lo <= fallback + 1e-9 && fallback <= hi + 1e-9;
    const double z = holds ? fallback : std::clamp(0.5 * (b.z0 + b.z1) - scene.table.height, lo, std::max(lo, hi));
    const double distance = holds ? -1.0 : std::abs(z - fallback);
    if (distance < best_distance) best = z, best_distance = distance;
  }
  return best;
}

// The headings square to the sides of a footprint that has flat sides (a box's four; none for a
// round one): the footprint's narrowest direction across, found every 3 degrees, the fingers
// closing along it and across it.
std::vector<double> SquareHeadings(const sim::World& world, const std::string& body) {
  double narrow = 1e9, wide = 0.0, narrow_at = 0.0;
  for (int i = 0; i < 60; ++i) {
    const double a = M_PI * i / 60.0;
    const std::vector<sim::WidthBand> w = sim::WidthProfile(world, body, {std::cos(a), std::sin(a)}, 1);
    if (w.empty()) return {};
    if (w[0].width < narrow - 1e-9) narrow = w[0].width, narrow_at = a;
    wide = std::max(wide, w[0].width);
  }
  if (narrow > 0.9 * wide) return {};  // round enough: no side to be square to
  // the fingers close along (-sin yaw, cos yaw): across the narrow side at narrow_at -+ pi/2
  return {narrow_at - 0.5 * M_PI, narrow_at + 0.5 * M_PI, narrow_at, narrow_at + M_PI};
}

}  // namespace

std::vector<GraspCandidate> SideGrasps(const scene::SceneSpec& scene, const scene::ObjectSpec& object,
                                       const std::array<double, 2>& xy, const GraspOptions& o, const sim::World* world,
                                       std::array<double, 2>* widths, double clear_ahead) {
  const double bearing = std::atan2(xy[1] - scene.robot_xy[1], xy[0] - scene.robot_xy[0]);
  const double fallback =
      std::clamp(0.5 * object.height, std::min(o.min_height, object.height - 0.02), object.height - 0.02);
  if (widths != nullptr) *widths = {1e9, 0.0};
  // headings square to a flat-sided footprint's sides first, then those symmetric about the
  // bearing: 0, +step, -step, +2 step, ...
  std::vector<std::pair<double, bool>> offsets;  // off the bearing; square to the sides
  const std::vector<double> squares = world != nullptr ? SquareHeadings(*world, object.name) : std::vector<double>{};
  for (const double yaw : squares) offsets.push_back({std::remainder(yaw - bearing, 2.0 * M_PI), true});
  for (int k = 0; k < o.headings; ++k) {
    const double step = 2.0 * M_PI / o.headings;
    const int m = (k + 1) / 2;
    const double off = (k % 2 == 1 ? 1 : -1) * m * step;
    const bool near_square = std::any_of(offsets.begin(), offsets.end(), [&](const auto& q) {
      return q.second && std::abs(std::remainder(q.first - off, 2.0 * M_PI)) < 0.5 * step;
    });
    if (!near_square) offsets.push_back({off, false});
  }
  std::vector<std::tuple<bool, double, GraspCandidate>> ranked;  // off square, off the bearing
  for (const auto& [off, square] : offsets) {
    if (std::abs(off) > o.max_off_bearing + 1e-9) continue;
    GraspCandidate g;
    g.yaw = bearing + off;
    g.off_bearing = std::abs(off);
    for (const double yaw : squares) {
      const double d = std::abs(std::remainder(g.yaw - yaw, 2.0 * M_PI));
      g.off_square = g.off_square < 0.0 ? d : std::min(g.off_square, d);
    }
    if (square) g.off_square = 0.0;
    const double height = world != nullptr ? HeightByShape(*world, scene, object, g.yaw, fallback, o, widths) : fallback;
    if (height < 0.0) continue;  // no height of the object fits the hand across this heading
    g.grasp_height = height;
    const Eigen::Vector3d dir(std::cos(g.yaw), std::sin(g.yaw), 0.0);
    g.grasp = Eigen::Vector3d(xy[0], xy[1], scene.table.height + height);
    double standoff = o.standoff;
    if (world != nullptr && clear_ahead > 0.0) {
      // the object's near side along the approach, from its axis
      const std::vector<sim::WidthBand> along = sim::WidthProfile(*world, object.name, dir.head<2>(), 1);
      if (!along.empty() && along[0].width > 0.0) {
        const double near_side = dir.head<2>().dot(Eigen::Vector2d(xy[0], xy[1])) - along[0].lo;
        standoff = std::max(standoff, near_side + clear_ahead);
      }
    }
    g.pre_grasp = g.grasp - standoff * dir;
    g.lift = g.grasp + Eigen::Vector3d(0, 0, o.lift);
    ranked.emplace_back(!square, std::abs(off - scene.Arm().approach_heading), g);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    return std::make_pair(std::get<0>(a), std::get<1>(a)) < std::make_pair(std::get<0>(b), std::get<1>(b));
  });
  std::vector<GraspCandidate> out;
  for (const auto& entry : ranked) out.push_back(std::get<2>(entry));
  return out;
}

}  // namespace qtree::motion
