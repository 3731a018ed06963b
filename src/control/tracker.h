// Running the STPIK hierarchy along a path: kinematic check, and closed loop in MuJoCo.
#pragma once

#include <string>
#include <vector>

#include "control/stpik.h"
#include "control/trajectory.h"
#include "sim/world.h"

namespace qtree::control {

// How a path ended.
enum class TrackStatus {
  kOk,               // tracked within tolerance, no constraint violated, final pose reached
  kJointLimit,       // a joint left its range
  kSelfCollision,    // two links came closer than self_minimum
  kCollision,        // a link came closer than obstacle_minimum to an object or the table
  kTrackingError,    // the path was lost (a higher-priority task held the end effector)
  kNotReached,       // the end pose was not reached within settle_time
  kContact,          // closed loop only: the arm touched something
};

const char* TrackStatusName(TrackStatus status);

// The outcome of a check or a closed-loop run.
struct TrackResult {
  TrackStatus status = TrackStatus::kOk;
  std::string reason;                  // what failed, which task, where
  double time = 0.0;                   // s along the path when it ended or failed
  double max_position_error = 0.0;     // m, along the path
  double max_orientation_error = 0.0;  // rad, along the path
  double final_position_error = 0.0;   // m
  double final_orientation_error = 0.0;  // rad
  double min_obstacle_distance = 1e9;  // m
  double min_self_distance = 1e9;      // m
  std::vector<sim::ArmVector> q;       // joint positions at every control step
  std::vector<std::string> contacts;   // closed loop: "body/body" touched by the arm
  // On a failure, what held the arm: the other ends of the distance tasks active then (or the
  // closest one on a collision, the body touched on a contact), each once, in order.
  std::vector<std::string> held_by;

  bool ok() const { return status == TrackStatus::kOk; }
};

// Where the arm's capsules went during a check: per window of kWindow steps and per capsule, a
// box holding the capsule's bounding sphere at each of those steps. An obstacle whose bounding
// sphere stays farther than Stpik::ObstacleReach() from all of them entered no solve.
struct SweptVolume {
  static constexpr int kWindow = 25;
  int capsules = 0;
  std::vector<Eigen::AlignedBox3f> boxes;  // window-major: boxes[w * capsules + c], rounded outward

  // After the solve of step `step` (the kinematics at that step's configuration).
  void Add(int step, const sim::ArmKinematics& kin);
  // A lower bound of the distance between the sphere and every capsule's over the steps added.
  double LowerDistance(const Eigen::Vector3d& centre, double radius) const;
  size_t bytes() const { return boxes.size() * sizeof(Eigen::AlignedBox3f); }
};

// Integrates the hierarchy's joint velocities along the path from q0, with no physics;
// `swept` (optional) gets where the arm went.
TrackResult Check(Stpik& stpik, const sim::ArmVector& q0, const CartesianPath& path, SweptVolume* swept = nullptr);

// A straight line in joint space from q0 to q1, no joint faster than `speed` (rad/s), checked
// at the controller's rate for joint limits, self-hits and clearance (no task acts on it).
// `duration` of the result's time is the line's.
TrackResult CheckJointLine(Stpik& stpik, const sim::ArmVector& q0, const sim::ArmVector& q1, double speed,
                           SweptVolume* swept = nullptr);

// Drives the simulated arm along the path: at every control step reads the joint state, solves
// the hierarchy and commands the servos (integrated reference plus damping feed-forward).
// Contacts between the arm and anything not in `allowed` (body names) end the run, or, with
// `stop_on_contact` false, are recorded (once each) while the run goes on to the end.
TrackResult Track(Stpik& stpik, sim::World& world, const CartesianPath& path,
                  const std::vector<std::string>& allowed = {}, bool stop_on_contact = true);

}  // namespace qtree::control
