// The stages of a relocation in a simulated world: side grasps, corridor screening, OMPL tool
// paths, the STPIK check of the whole arm, execution in MuJoCo.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/check_memo.h"
#include "control/stpik.h"
#include "motion/cartesian_planner.h"
#include "motion/relocation.h"
#include "motion/stages.h"
#include "scene/scene_spec.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"

namespace qtree::motion {

class PhysicalStages : public RelocationStages {
 public:
  // Stages for relocating `object` (in `scene`, standing in `world`); `kin` is the arm's
  // kinematics for `world`.
  // `memo` (optional, not owned) remembers the STPIK checks across relocations in this world.
  PhysicalStages(const scene::SceneSpec& scene, const RelocationOptions& options, sim::World& world,
                 sim::ArmKinematics& kin, const scene::ObjectSpec& object, control::CheckMemo* memo = nullptr);

  std::vector<GraspCandidate> Grasps() override;
  std::optional<Refusal> GraspRefusal() const override { return grasp_refusal_; }
  std::optional<std::vector<std::string>> Corridor(const GraspCandidate& grasp) override;
  StageResult<ToolPaths> PlanApproach(const GraspCandidate& grasp) override;
  StageResult<ToolPaths> PlanTransfer(const GraspCandidate& grasp, const Destination& destination) override;
  std::optional<ToolPaths> PlanTransferAround(const GraspCandidate& grasp, const Destination& destination) override;
  StageResult<CheckedMove> CheckApproach(const ToolPaths& paths) override;
  StageResult<CheckedMove> CheckTransfer(const CheckedMove& approach, const ToolPaths& paths,
                                         const Destination& destination) override;
  std::optional<Refusal> Execute(const GraspCandidate& grasp, const CheckedMove& approach,
                                 const CheckedMove& transfer, const Destination& destination,
                                 std::vector<sim::ArmVector>* trajectory) override;
  void SetDown(const Destination& destination) override;
  double SimulatedSeconds() const override { return simulated_; }
  // The successful execution's frames (RelocationOptions::record_fps).
  MotionRecord TakeRecord() { return std::move(record_); }
  // How the hand held the object in the successful execution.
  const GripFigures& grip() const { return grip_; }
  // The margins of the last move executed in physics, held or not (none measured before one).
  const Margins& margins() const { return margins_; }

 private:
  // The hand carrying the object taken by `grasp`.
  // The carry and retreat: planned by OMPL, or (`around`) on ArcCarry's arc.
  StageResult<ToolPaths> PlanCarry(const GraspCandidate& grasp, const Destination& destination, bool around);
  // The carry as an arc about the base when it turns beyond options.arc_carry_beyond (status
  // kNoPath when it turns less or a segment is not clear).
  PlanResult ArcCarry(const ToolState& start, const ToolState& goal, const HandVolume& carrying) const;
  HandVolume Carrying(const GraspCandidate& grasp) const;
  // The height transfers run at (z).
  double SafeHeight() const;
  // A phase checked at the brisk, then the careful speeds, from q0.
  CheckedPhase CheckPhase(const sim::ArmVector& q0, const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                          const std::vector<ToolState>& states);
  // Checks the phases of `paths` in turn from q0; the refusal names the failing phase.
  StageResult<CheckedMove> CheckPhases(const sim::ArmVector& q0, const ToolPaths& paths,
                                       const std::vector<const char*>& names);
  // control::Check and CheckJointLine with the stages' controller, through the memo if any.
  control::TrackResult RunCheck(const sim::ArmVector& q0, const control::CartesianPath& path);
  control::TrackResult RunJointLine(const sim::ArmVector& q0, const sim::ArmVector& q1, double speed);
  // The refusal of a failed check in `phase`, with the objects that held the arm.
  Refusal RefusedByCheck(const char* phase, const control::TrackResult& check) const;

  const scene::SceneSpec& scene_;
  const RelocationOptions& options_;
  const HandVolume hand_;  // the planner's volume of the arm's hand (PlannerHand)
  sim::World& world_;
  std::optional<Refusal> grasp_refusal_;
  sim::ArmKinematics& kin_;
  const scene::ObjectSpec& object_;
  std::array<double, 3> start_;                // where the object stands
  std::vector<sim::ObstacleShape> all_;        // the world as the planner and the check know it
  CartesianPlanner with_object_;               // the object is an obstacle
  CartesianPlanner without_object_;            // the object is being handled
  CartesianPlanner table_only_;                // movable objects ignored
  std::vector<CartesianPlanner> each_object_;  // one per other movable object
  Eigen::Vector3d p_home_;
  Eigen::Matrix3d R_home_;
  double home_bearing_ = 0.0;   // of the tool at home, from the base axis (rad)
  double turn_sign_ = 1.0;      // joint 1's turn per radian of the tool's bearing

  // Home turned about the base axis so that the tool's bearing is `bearing`.
  sim::ArmVector TurnedHome(double bearing) const;
  control::Stpik stpik_;                       // the check's controller
  control::CheckMemo* memo_;                   // not owned; may be null
  std::optional<sim::Snapshot> before_;        // the state before the first execution
  double simulated_ = 0.0;
  MotionRecord record_;
  GripFigures grip_;
  Margins margins_;
};

}  // namespace qtree::motion
