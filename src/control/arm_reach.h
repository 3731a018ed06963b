// Where an arm can take a side grasp: the tool level (its approach horizontal, the fingers
// closing horizontally) reached by the STPIK from home, clear of itself and the table, mapped
// over heights and distances from the base axis.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "control/stpik.h"
#include "control/tracker.h"
#include "sim/arm_check.h"
#include "sim/arm_kinematics.h"

namespace qtree::control {

// The tool's side-grasp orientation heading `yaw` (from the base): z along the approach, x
// across (the fingers' closing line), y up.
Eigen::Matrix3d SideGraspRotation(double yaw);

// One pose reached (or not) by the STPIK integrated from a start configuration.
struct PoseReach {
  bool reached = false;            // within 1 mm and 1 deg, nothing hit, every joint in range
  sim::ArmVector q = sim::ArmVector::Zero();  // where it ended (rad)
  double position_error = 0.0;     // m
  double orientation_error = 0.0;  // rad
  double min_self_distance = 0.0;  // m, the smallest along the way
  double min_table_distance = 0.0; // m
  double end_self_distance = 0.0;  // m, where it ended
  double end_table_distance = 0.0; // m
  std::string why;                 // when not reached: "position 12.0 mm off", "self-hit", ...
};

// Drives the tool from `q0` to the pose `target` (no path: the STPIK's gains close the gap),
// the table top a plane at `table_z`, for at most `seconds` of the controller's time.
PoseReach ReachPose(sim::ArmKinematics& kin, const StpikOptions& options, const sim::ArmVector& q0,
                    const PoseTarget& target, double table_z, double seconds = 6.0);

// The heights above the base a side grasp is mapped at (the grasps of the bundled objects: at
// least 7 cm up, at half the object's height) and the headings off the bearing (rad).
inline const std::vector<double> kSideGraspHeights = {0.07, 0.10, 0.15};
inline const std::vector<double> kSideGraspHeadings = {0.0, M_PI / 4, M_PI / 2, -M_PI / 4, -M_PI / 2};

// Maps the side-grasp band of an arm (sim::ReachBand): at each height above its base, for each
// heading of the approach off the bearing, the distances from the base axis (bearing 0) where
// the tool is reached level, walked outward and inward from the first distance reached from
// home, step by step, each pose from the last one reached. The band is the first heading's at
// every height (give the radial approach, 0, first: the grasps nearest the bearing come first).
sim::ReachBand MapSideGraspBand(sim::ArmKinematics& kin, const std::vector<double>& heights,
                                const std::vector<double>& headings, double step = 0.01);

// A level pose for an arm's home: the tool level at a point, clear of itself and the table, with
// the widest margin to its joints' limits.
struct LevelHome {
  sim::ArmVector q = sim::ArmVector::Zero();
  double heading = 0.0;  // rad: the tool's approach off the bearing from the base
  double margin = 0.0;   // the smallest share of a joint's range left on either side
  double self_distance = 0.0, table_distance = 0.0;  // m
  double smallest_singular = 0.0;  // of the tool's Jacobian (its arm's columns): 0 at a singularity
  int lines_tracked = 0;  // of the trial moves from it (kHomeTrials) the STPIK tracked along their path
};

// The moves a home is tried with: from home over to above a side grasp and down to it, at
// these heights (m above the base), bearings (rad) and distances (m, from the home's own):
// the planner's shape of approach, on the branch of the arm's inverse kinematics home is on.
inline const std::vector<double> kHomeTrialHeights = {0.07, 0.15};
inline const std::vector<double> kHomeTrialBearings = {-0.5, 0.0, 0.5};
inline const std::vector<double> kHomeTrialDistances = {-0.1, 0.1};

// Searches for level homes: from `tries` configurations drawn uniformly in the middle 80 % of the
// joints' ranges (seeded; continuous joints within +-pi), the STPIK (without its posture task) takes the tool
// to the level pose `out` m from the base axis (bearing 0) and `up` m above the base, heading
// each of kSideGraspHeadings in turn. Those reached with every pair of links and the table
// farther apart than the STPIK's activation thresholds; the `keep` of widest margin are tried
// with the trial moves, and returned most moves tracked first, then widest margin (`level`:
// how many were found).
std::vector<LevelHome> FindLevelHomes(sim::ArmKinematics& kin, double out, double up, uint64_t seed, int tries,
                                      size_t keep, int* level = nullptr);

}  // namespace qtree::control
