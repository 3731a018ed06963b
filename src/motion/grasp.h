// Side grasps: the horizontal approaches to an object and their key tool poses.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/world.h"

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
  // angle from the nearest heading square to a flat-sided footprint's sides (rad): 0 for a
  // square one; -1 when the footprint is round or its shape unknown
  double off_square = -1.0;
  double off_bearing = 0.0;       // |yaw - the bearing from the base| (rad)
};

// Options of the grasp generator.
struct GraspOptions {
  int headings = 12;              // candidate headings around the object's axis
  double max_off_bearing = 1.6;   // largest angle between heading and the base's bearing (rad)
  double standoff = 0.12;         // pre-grasp distance back along the approach (m)
  double lift = 0.08;             // lift height (m)
  double min_height = 0.07;       // lowest grasp height above the table (m)
  // widths across the fingers the hand takes (m): the fingers open about 15 cm; a grip holds
  // by friction from 1.5 to 10 cm (wider, the pads meet the object with their tips)
  double min_width = 0.015;
  double max_width = 0.10;

  // Each field once: visit(name, member, help); the cache key and the checks come from it.
  template <class V>
  static void Fields(V& v) {
    v("headings", &GraspOptions::headings, "candidate headings around the object's axis");
    v("max_off_bearing", &GraspOptions::max_off_bearing, "largest angle between heading and the base's bearing (rad)");
    v("standoff", &GraspOptions::standoff, "pre-grasp distance back along the approach (m)");
    v("lift", &GraspOptions::lift, "lift height (m)");
    v("min_height", &GraspOptions::min_height, "lowest grasp height above the table (m)");
    v("min_width", &GraspOptions::min_width, "narrowest width across the fingers held by friction (m)");
    v("max_width", &GraspOptions::max_width, "widest width across the fingers held by friction (m)");
  }
};

// Candidates for an object at (x, y): headings that the arm can come from (within
// max_off_bearing of the bearing from the base), nearest the arm's approach heading first (its
// description's approach_heading off the bearing: the bearing itself for the Jaco2). A cylinder or box
// is taken at half its height (at least min_height); with `world` given, the object's shape
// there decides: for each heading, the heights where its width across the fingers is within
// the hand's range, the one nearest that default taken (a bottle by its body, not its neck),
// and a heading that no height fits is dropped. *widths (when given) gets the narrowest and
// widest width met, for the refusal when no heading is left. With `world`, a pre-grasp also stands
// at least `clear_ahead` (the room the open hand needs ahead of the tool centre, clearance
// included) from the object's near side: a box taken across its narrow side is deep along the
// approach.
std::vector<GraspCandidate> SideGrasps(const scene::SceneSpec& scene, const scene::ObjectSpec& object,
                                       const std::array<double, 2>& xy, const GraspOptions& options,
                                       const sim::World* world = nullptr, std::array<double, 2>* widths = nullptr,
                                       double clear_ahead = 0.0);

}  // namespace qtree::motion
