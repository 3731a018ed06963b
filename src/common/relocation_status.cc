// The names of how a relocation ended and of the stage that refused it.
#include "common/relocation_status.h"

namespace qtree {

const char* StatusName(RelocationStatus status) {
  switch (status) {
    case RelocationStatus::kFeasible: return "";
    case RelocationStatus::kOccluded: return "occluded";
    case RelocationStatus::kNoGrasp: return "no_grasp";
    case RelocationStatus::kNoPath: return "no_path";
    case RelocationStatus::kNoIk: return "no_ik";
    case RelocationStatus::kJointLimit: return "joint_limit";
    case RelocationStatus::kSelfCollision: return "self_collision";
    case RelocationStatus::kCollision: return "collision";
    case RelocationStatus::kGraspFailed: return "grasp_failed";
    case RelocationStatus::kGraspSlipped: return "grasp_slipped";
    case RelocationStatus::kDisturbedOthers: return "disturbed_others";
    case RelocationStatus::kMisplaced: return "misplaced";
    case RelocationStatus::kUnstable: return "unstable";
    case RelocationStatus::kNoPlace: return "no_place";
    case RelocationStatus::kNoGraspWidth: return "no_grasp_width";
    case RelocationStatus::kUnknownObject: return "unknown_object";
  }
  return "?";
}

const char* StageName(RelocationStage stage) {
  switch (stage) {
    case RelocationStage::kNone: return "none";
    case RelocationStage::kPlanning: return "planning";
    case RelocationStage::kCheck: return "stpik_check";
    case RelocationStage::kPhysics: return "physics";
  }
  return "?";
}

}  // namespace qtree
