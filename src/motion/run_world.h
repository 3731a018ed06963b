// The world a move runs in: the scene's own, or a copy with the objects out of the arm's
// reach fixed where they stand (fewer bodies to step), or one of its own physics.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "motion/physics_run.h"
#include "scene/scene_spec.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"

namespace qtree::motion {

// `world` itself, or a copy with the objects no checked configuration of the move comes within
// options.freeze_margin of fixed, or (`own`) a world composed from `scene` (another fidelity's
// physics) starting from `world`'s state.
class RunWorld {
 public:
  RunWorld(const scene::SceneSpec& scene, const RelocationOptions& o, sim::World& world, sim::ArmKinematics& kin,
           const MovePlan& plan, bool own);
  sim::World& world() { return *world_; }
  sim::ArmKinematics& kin() { return *kin_; }
  // The move runs in a copy: its end state goes back to the caller's world.
  bool copy() const { return reduced_ != nullptr; }

 private:
  std::unique_ptr<sim::World> reduced_;
  std::unique_ptr<sim::ArmKinematics> reduced_kin_;
  sim::World* world_;
  sim::ArmKinematics* kin_;
};

}  // namespace qtree::motion
