// Executing a checked move in MuJoCo with the STPIK controller, judged by the contacts: the
// physics steps (close, hold, follow a path, release, go home) written once.
#pragma once

#include <array>
#include <set>
#include <string>
#include <vector>

#include "motion/relocation.h"
#include "motion/stages.h"
#include "scene/scene_spec.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"

namespace qtree::motion {

// What one physics run needs: the object, its checked paths and where it goes.
struct MovePlan {
  std::string object;
  const scene::ObjectSpec* spec = nullptr;
  double grasp_height = 0.0;                 // above the table (m)
  double start_z = 0.0;                      // the object's centre height at the start (m)
  Destination destination = {0.0, 0.0};
  const CheckedMove* approach = nullptr;     // home to the grasp, then the lift
  const CheckedMove* transfer = nullptr;     // the carry to the set-down, the retreat, home
};

// How a physics run ended, and the joint positions it went through.
struct PhysicsRun {
  RelocationStatus status = RelocationStatus::kFeasible;
  std::string detail;
  std::vector<sim::ArmVector> trajectory;
  double simulated = 0.0;  // seconds of simulated time
  MotionRecord record;     // with RelocationOptions::record_fps, when it held
  GripFigures grip;        // how the hand held the object (measured when it got that far)
  Margins margins;         // each quantity the verdict reads, as far as the run got
  bool ok() const { return status == RelocationStatus::kFeasible; }
};

// Executes a checked move in MuJoCo with the same controller (its path tolerances looser in
// closed loop: servo lag under load), in a world of only the objects it can touch (the others
// fixed where they stand), and judges it by what the physics did. On success the state goes
// back to `world`; on failure `world` may be anywhere (the caller restores it). `all` are the
// obstacles the controller keeps clear of.
// With `own_world` the move runs in a world composed from `scene` (its physics, a reference
// fidelity's) even when no object is fixed, starting from `world`'s state.
PhysicsRun ExecuteInPhysics(const scene::SceneSpec& scene, const RelocationOptions& options, sim::World& world,
                            sim::ArmKinematics& kin, const std::vector<sim::ObstacleShape>& all,
                            const MovePlan& plan, bool own_world = false);

// ExecuteInPhysics; where its verdict came within options.adjudicate_band of a limit (where the
// step may decide it), the move again from `before` at the reference fidelity
// (options.reference_timestep), whose verdict is the answer (margins.adjudicated, and said in
// the detail of a refusal). `simulated` counts both runs.
PhysicsRun ExecuteAdjudicated(const scene::SceneSpec& scene, const RelocationOptions& options, sim::World& world,
                              sim::ArmKinematics& kin, const std::vector<sim::ObstacleShape>& all,
                              const MovePlan& plan, const sim::Snapshot& before);

// The controller's options with the path tolerances widened to the lag that the published joint
// speeds cause in free space (clearance and joint limits are tasks, not tolerances; the end of
// every path stays strict): the check and the closed loop share them.
control::StpikOptions AlongPathsLoosened(control::StpikOptions options);

// The obstacles without the named ones.
std::vector<sim::ObstacleShape> Without(const std::vector<sim::ObstacleShape>& all,
                                        const std::set<std::string>& names);

}  // namespace qtree::motion
