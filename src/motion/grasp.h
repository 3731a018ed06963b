// Side grasps: the horizontal approaches to an object and their key tool poses.
#pragma once

#include <Eigen/Dense>

#include <vector>

#include "scene/scene_spec.h"

namespace qtree::motion {

// Tool-centre orientation for a horizontal approach of heading `yaw` (rad, world frame): tool z
// along the approach, tool x horizontal (the fingers close along it), tool y up.
Eigen::Matrix3d SideGraspRotation(double yaw);

// One way to take an object from the side.
struct GraspCandidate {
  double yaw = 0.0;               // heading of the approach (from the hand toward the object)
  Eigen::Vector3d pre_grasp;      // tool centre before going in (standoff back along the approach)
  Eigen::Vector3d grasp;          // tool centre on the object's axis
  Eigen::Vector3d lift;           // tool centre after lifting
  double grasp_height = 0.0;      // above the table (m)
};

// Options of the grasp generator.
struct GraspOptions {
  int headings = 12;              // candidate headings around the object's axis
  double max_off_bearing = 1.6;   // largest angle between heading and the base's bearing (rad)
  double standoff = 0.12;         // pre-grasp distance back along the approach (m)
  double lift = 0.08;             // lift height (m)
  double min_height = 0.07;       // lowest grasp height above the table (m)
};

// Candidates for an object at (x, y): headings that the arm can come from (within
// max_off_bearing of the bearing from the base), nearest to the bearing first.
std::vector<GraspCandidate> SideGrasps(const scene::SceneSpec& scene, const scene::ObjectSpec& object,
                                       const std::array<double, 2>& xy, const GraspOptions& options);

}  // namespace qtree::motion
