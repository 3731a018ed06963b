// Side grasps.
#include "motion/grasp.h"

#include <algorithm>
#include <cmath>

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

std::vector<GraspCandidate> SideGrasps(const scene::SceneSpec& scene, const scene::ObjectSpec& object,
                                       const std::array<double, 2>& xy, const GraspOptions& o) {
  const double bearing = std::atan2(xy[1] - scene.robot_xy[1], xy[0] - scene.robot_xy[0]);
  const double height =
      std::clamp(0.5 * object.height, std::min(o.min_height, object.height - 0.02), object.height - 0.02);
  std::vector<std::pair<double, GraspCandidate>> ranked;
  for (int k = 0; k < o.headings; ++k) {
    // headings symmetric about the bearing: 0, +step, -step, +2 step, ...
    const double step = 2.0 * M_PI / o.headings;
    const int m = (k + 1) / 2;
    const double off = (k % 2 == 1 ? 1 : -1) * m * step;
    if (std::abs(off) > o.max_off_bearing + 1e-9) continue;
    GraspCandidate g;
    g.yaw = bearing + off;
    g.grasp_height = height;
    const Eigen::Vector3d dir(std::cos(g.yaw), std::sin(g.yaw), 0.0);
    g.grasp = Eigen::Vector3d(xy[0], xy[1], scene.table.height + height);
    g.pre_grasp = g.grasp - o.standoff * dir;
    g.lift = g.grasp + Eigen::Vector3d(0, 0, o.lift);
    ranked.emplace_back(std::abs(off), g);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<GraspCandidate> out;
  for (const auto& [off, g] : ranked) out.push_back(g);
  return out;
}

}  // namespace qtree::motion
