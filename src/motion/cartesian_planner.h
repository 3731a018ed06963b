// Planning the tool centre's path in (x, y, z, yaw) with OMPL, the hand and wrist (and the
// carried object) kept clear of the objects and the table.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/arm_kinematics.h"

namespace qtree::motion {

// A tool-centre state: position and the heading of the side-grasp orientation.
struct ToolState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

// The volume that moves with the tool centre, in the tool frame (z along the approach): the
// stated figures of a capsule about the approach axis and one behind it for the wrist (the
// Jaco2's), or the arm's own capsules (`parts`, PlannerHand).
struct HandVolume {
  double hand_radius = 0.045;   // fingers and palm (m)
  double hand_front = 0.02;     // from the tool centre forward (m)
  // Near the object (the last straight approach, and the hand closed on it) the volume reaches
  // only this far ahead of the tool centre, its rounded front included (m): the Jaco2's open
  // fingertips stay 0.6 cm behind the tool centre, closed on an object they reach 2.6 cm ahead,
  // off its sides. An object just beyond the one grasped is then left to the STPIK check, which
  // sees the fingers as they are.
  double grasp_reach = 0.02;
  double hand_back = 0.16;      // to the wrist (m)
  double wrist_radius = 0.045;
  double wrist_back = 0.30;
  // The arm's capsules instead of the two above when not empty, in the level tool frame
  // (x forward, y left, z up); at the object the fingers' are left out (near_object).
  std::vector<sim::HandPart> parts;
  bool near_object = false;
  // The carried object, when there is one: a vertical capsule about the tool centre.
  bool carrying = false;
  double object_radius = 0.0;
  double object_below = 0.0;    // from the tool centre down to the object's base (m)
  double object_above = 0.0;    // up to its top (m)

  // The volume near the object: its front no farther ahead than the fingers reach there.
  HandVolume AtTheObject() const;
  // How far the volume reaches ahead of the tool centre, its round included (at least 0); how far behind
  // it, to the wrist; and beside the approach axis (m).
  double Front() const;
  double Back() const;
  double HalfWidth() const;
};

// The planner's volume of a world's arm: its description's figures (`planner_hand:`), else its
// hand's, last link's, wrist link's and fingers' capsules at home (sim::World::hand_parts).
HandVolume PlannerHand(const sim::World& world);

// Options of a plan.
struct PlannerOptions {
  double clearance = 0.008;         // required gap to objects and the table (m)
  int max_iterations = 4000;        // planner iterations (deterministic budget)
  double range = 0.08;              // RRTConnect step (m)
  uint64_t seed = 1;
  double table_height = 0.0;        // z of the table top
  Eigen::Vector3d lo = Eigen::Vector3d(-1, -1, 0), hi = Eigen::Vector3d(1, 1, 2);  // bounds

  // Each field once: visit(name, member, help); the cache key and the checks come from it.
  template <class V>
  static void Fields(V& v) {
    v("clearance", &PlannerOptions::clearance, "required gap to objects and the table (m)");
    v("max_iterations", &PlannerOptions::max_iterations, "planner iterations (deterministic budget)");
    v("range", &PlannerOptions::range, "RRTConnect step (m)");
    v("seed", &PlannerOptions::seed, "the planner's random seed");
    v("table_height", &PlannerOptions::table_height, "z of the table top (m)");
    v("lo", &PlannerOptions::lo, "the tool's workspace bounds, low corner (m)");
    v("hi", &PlannerOptions::hi, "the tool's workspace bounds, high corner (m)");
  }
};

// Status of a planning call.
enum class PlanStatus { kOk, kStartInvalid, kGoalInvalid, kNoPath };
const char* PlanStatusName(PlanStatus status);

// The result: waypoints from start to goal (simplified), and what was in the way.
struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<ToolState> waypoints;
  std::string blocking;  // the obstacle that made the start or goal invalid
  int iterations = 0;
};

// Plans with OMPL's RRTConnect over R^3 x SO(2), with a deterministic sampler seeded per call,
// linear nearest neighbours and a count-bounded termination (so that the same call gives the
// same path), then shortcuts the path greedily. A straight segment is tried first.
class CartesianPlanner {
 public:
  CartesianPlanner(std::vector<sim::ObstacleShape> obstacles, PlannerOptions options);

  // The first obstacle (name) that the volume at `s` comes closer to than the clearance, or
  // nullopt when `s` is valid.
  std::optional<std::string> Collides(const ToolState& s, const HandVolume& volume) const;
  // Whether the straight segment a-b is valid, sampled every 5 mm and 0.05 rad.
  bool SegmentValid(const ToolState& a, const ToolState& b, const HandVolume& volume) const;

  PlanResult Plan(const ToolState& start, const ToolState& goal, const HandVolume& volume) const;

 private:
  std::vector<sim::ObstacleShape> obstacles_;
  PlannerOptions options_;
};

}  // namespace qtree::motion
