// How a relocation ended, which stage of the motion layer refused it and the seconds each stage
// spent: the one list of each, with its names, that the motion layer, the oracle's caches, the
// API and the Python module share.
#pragma once

namespace qtree {

// How a relocation attempt ended (its JSON name: StatusName).
enum class RelocationStatus {
  kFeasible,         // ""
  kOccluded,         // "occluded": some approach is blocked by objects
  kNoGrasp,          // "no_grasp": no side grasp can reach the object
  kNoPath,           // "no_path": no collision-free tool path
  kNoIk,             // "no_ik": the arm cannot follow the path (lost it, or never reached)
  kJointLimit,       // "joint_limit"
  kSelfCollision,    // "self_collision"
  kCollision,        // "collision": the arm comes too close to, or touches, something else
  kGraspFailed,      // "grasp_failed": fewer than two fingers on the object
  kGraspSlipped,     // "grasp_slipped": the object left the hand, or was not lifted
  kDisturbedOthers,  // "disturbed_others": another object moved
  kMisplaced,        // "misplaced": off its place, or tilted there
  kUnstable,         // "unstable": MuJoCo diverged
  kNoPlace,          // "no_place": no free relocation slot
  kNoGraspWidth,     // "no_grasp_width": no height of the object fits the hand's opening
  kUnknownObject,    // "unknown_object"
};
// The name in JSON and messages ("" for kFeasible).
const char* StatusName(RelocationStatus status);

// The stage of a relocation attempt that refused it.
enum class RelocationStage {
  kNone,      // not refused
  kPlanning,  // grasp candidates, corridors and blockers, OMPL tool paths
  kCheck,     // the STPIK check of the whole arm
  kPhysics,   // execution in MuJoCo, judged by the contacts
};
// "none", "planning", "stpik_check", "physics".
const char* StageName(RelocationStage stage);

// Seconds spent by each stage of a relocation (JSON "timing", Python .timing: Fields' names).
struct RelocationTiming {
  double grasps = 0.0;       // grasp candidates and their approach corridors
  double planning = 0.0;     // OMPL tool paths
  double stpik_check = 0.0;  // the STPIK check of the whole arm
  double physics = 0.0;      // execution in MuJoCo and the verdict
  double total = 0.0;
  double simulated = 0.0;    // simulated seconds of the executions (not wall time)

  // Each field: visit(name, member, help).
  template <class V>
  static void Fields(V& v) {
    v("grasps", &RelocationTiming::grasps, "s: grasp candidates and their approach corridors");
    v("planning", &RelocationTiming::planning, "s: OMPL tool paths");
    v("stpik_check", &RelocationTiming::stpik_check, "s: the STPIK check of the whole arm");
    v("physics", &RelocationTiming::physics, "s: execution in MuJoCo and the verdict");
    v("total", &RelocationTiming::total, "s: the whole question");
    v("simulated", &RelocationTiming::simulated, "simulated seconds of the executions (not wall time)");
  }
};

}  // namespace qtree
