// A relocation attempt as a pipeline of stages (grasp candidates, corridor and blockers, tool
// paths, STPIK check, execution and verdict) and the short search over grasps and destinations
// that drives them. The search knows the stages only through this interface, so it is tested
// with scripted stages and no MuJoCo model.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "control/tracker.h"
#include "control/trajectory.h"
#include "motion/cartesian_planner.h"
#include "motion/grasp.h"
#include "motion/relocation.h"

namespace qtree::motion {

using Destination = std::array<double, 2>;  // x, y on the table

// What a stage gives: its value, or why it refused.
template <class T>
struct StageResult {
  std::optional<T> value;
  Refusal refusal;
  bool ok() const { return value.has_value(); }
  static StageResult Ok(T v) { return StageResult{std::move(v), {}}; }
  static StageResult Refused(Refusal r) { return StageResult{std::nullopt, std::move(r)}; }
};

// Tool paths of one part of a move, phase by phase. Each phase starts at rest where the one
// before ended, the first at the full pose (start_p, start_R).
struct ToolPaths {
  // Where the arm goes in joint space before the first phase (the approach of an object at a
  // bearing far from home's: home turned about the base axis); nullopt: it starts where it is.
  std::optional<sim::ArmVector> transit_to;
  Eigen::Vector3d start_p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d start_R = Eigen::Matrix3d::Identity();
  std::vector<std::vector<ToolState>> phases;
};

// A phase timed and checked: the path the controller follows and the STPIK check's verdict.
struct CheckedPhase {
  control::CartesianPath path;
  control::TrackResult check;
};

// Checked phases of one part of a move; the transfer also has its joint-space way home.
struct CheckedMove {
  std::vector<CheckedPhase> phases;  // approach: {approach, lift}; transfer: {carry, retreat}
  control::TrackResult transit;      // approach: the joint-space way to ToolPaths::transit_to (or empty)
  control::TrackResult homing;
};

// The stages of one relocation (of one object, in one world state).
class RelocationStages {
 public:
  virtual ~RelocationStages() = default;
  // Side grasps of the object, in the order to try them.
  virtual std::vector<GraspCandidate> Grasps() = 0;
  // After Grasps() returned none: why, when the object's shape refused them (no height fits the
  // hand); nullopt when the headings simply left none.
  virtual std::optional<Refusal> GraspRefusal() const { return std::nullopt; }
  // The grasp's approach corridor: nullopt when the table itself is in the way (no relocation
  // helps), else the objects in the way (empty: clear).
  virtual std::optional<std::vector<std::string>> Corridor(const GraspCandidate& grasp) = 0;
  // OMPL tool paths: home to the grasp, then the lift.
  virtual StageResult<ToolPaths> PlanApproach(const GraspCandidate& grasp) = 0;
  // OMPL tool paths: the carry from the lift to the set-down at `destination`, then the retreat.
  virtual StageResult<ToolPaths> PlanTransfer(const GraspCandidate& grasp, const Destination& destination) = 0;
  // Another carry to the same place, tried when PlanTransfer's carry is refused (in planning or
  // in the check): round the base on an arc (nullopt: none).
  virtual std::optional<ToolPaths> PlanTransferAround(const GraspCandidate& /*grasp*/, const Destination& /*destination*/) {
    return std::nullopt;
  }
  // The STPIK check of the whole arm along the approach and lift.
  virtual StageResult<CheckedMove> CheckApproach(const ToolPaths& paths) = 0;
  // The STPIK check of the carry and retreat from where the approach left the arm, then home.
  virtual StageResult<CheckedMove> CheckTransfer(const CheckedMove& approach, const ToolPaths& paths,
                                                 const Destination& destination) = 0;
  // Execution in MuJoCo judged by the contacts: nullopt when it held (the world left after the
  // move, the executed joint positions in *trajectory), else the refusal (the world as it was).
  virtual std::optional<Refusal> Execute(const GraspCandidate& grasp, const CheckedMove& approach,
                                         const CheckedMove& transfer, const Destination& destination,
                                         std::vector<sim::ArmVector>* trajectory) = 0;
  // Without physics: the object set down at its place.
  virtual void SetDown(const Destination& destination) = 0;
  // Simulated seconds of the executions so far.
  virtual double SimulatedSeconds() const { return 0.0; }
};

// How the search may use physics.
struct SearchLimits {
  bool physics = true;      // execute in MuJoCo (false: planning and the check decide)
  int physics_attempts = 2; // executions tried before giving up
  bool keep_checked_path = false;  // without physics: the answer's trajectory is the checked joint path
};

// Tries every grasp (in the stages' order) and, for a grasp whose approach is clear, planned
// and checked, every destination in order, until one passes execution. Refusals become the
// answer: the last one's status and stage, and the blocker sets of every approach, minimal,
// without those naming a `settled` object (not to be moved again). Times every stage.
Relocation SearchRelocation(RelocationStages& stages, const std::vector<Destination>& destinations,
                            const std::set<std::string>& settled, const SearchLimits& limits);

// A tool speed: mean linear (m/s) and angular (rad/s) speed along a segment.
struct ToolSpeed {
  double linear = 0.2;
  double angular = 0.3;
};

// A path through tool states from the full pose (p0, R0), each segment timed by a quintic from
// rest to rest at the mean speed (at least 0.3 s).
control::CartesianPath PathThrough(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                                   const std::vector<ToolState>& states, const ToolSpeed& speed);

// Times a phase at each speed in turn (brisk first) and checks it, until the check passes; a
// timing before the last is taken at once only if the tool kept within `share` of the
// along-path tolerances of `o`, else it is kept in case no slower one passes. When none passes,
// the last one tried is returned (its failure is the one to report).
CheckedPhase CheckAtSpeeds(const std::vector<ToolSpeed>& speeds,
                           const std::function<control::CartesianPath(const ToolSpeed&)>& timed,
                           const std::function<control::TrackResult(const control::CartesianPath&)>& check,
                           const control::StpikOptions& o, double share);

// The relocation status of a controller failure.
RelocationStatus StatusOf(control::TrackStatus status);

// Keeps only the minimal sets (drops duplicates and supersets), each sorted.
std::vector<std::vector<std::string>> MinimalSets(std::vector<std::vector<std::string>> sets);

}  // namespace qtree::motion
