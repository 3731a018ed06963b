// Kinematics of the arm at any joint configuration, on a scratch copy of a World's data:
// tool pose, Jacobians and the collision primitives the set-based tasks measure.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "sim/world.h"

namespace qtree::sim {

// Joint vectors hold 7 entries: a 6-joint arm's 7th is the joint that is not there (always 0,
// its Jacobian columns zero, no limit task, never commanded), so that the 7-joint arms' solves
// are the same operations whatever arm is described.
constexpr int kArmDof = 7;
using ArmVector = Eigen::Matrix<double, kArmDof, 1>;
using ArmJacobian = Eigen::Matrix<double, 3, kArmDof>;

// An arm's joint positions (6 or 7, as a World gives them) as an ArmVector.
ArmVector ToArmVector(const std::vector<double>& q);

// A capsule of the arm's collision geometry, in its body's frame.
struct ArmCapsule {
  int body = -1;          // MuJoCo body id
  int link = 0;           // 1..7 for the arm's links, 8 for the fingers (chain order)
  std::string name;       // geom name
  Eigen::Vector3d a_B;    // segment end points in the body frame (m)
  Eigen::Vector3d b_B;
  double radius = 0.0;    // m
};

// The arm's collision capsules (and cylinders, as capsules reaching half a radius past their flat
// ends: conservative) in their bodies' frames: the chain's links 1..dof, the hand's counted with
// the last link, the fingers' as link dof + 1.
std::vector<ArmCapsule> ArmCapsules(const mjModel* m, const scene::ArmDescription& arm);

// The capsules of the hand, the last two links and the fingers (ArmCapsules: links dof - 1 and
// up) where they stand in `d`, in the level tool frame (HandPart); none without the tool site.
std::vector<HandPart> HandPartsAtHome(const mjModel* m, const mjData* d, const scene::ArmDescription& arm);

// A static obstacle as the set-based tasks see it, in the world frame.
struct ObstacleShape {
  enum class Kind { kCapsule, kBox, kPlane } kind = Kind::kCapsule;
  std::string name;
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  // capsule: segment ends; box: centre
  Eigen::Vector3d b_W = Eigen::Vector3d::Zero();
  double radius = 0.0;                            // capsule radius (m)
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  // box orientation
  Eigen::Vector3d half = Eigen::Vector3d::Zero();      // box half sizes (m)
  double height = 0.0;                                 // plane: z of the plane (m)
};

// Joint limits of the arm (rad).
struct ArmLimits {
  ArmVector lo, hi;
  ArmVector max_speed;  // rad/s, the published joint speeds
};

// Forward kinematics and Jacobians of the arm of a World, on its own mjData.
class ArmKinematics {
 public:
  // Uses the world's model (not owned; it must outlive this object).
  explicit ArmKinematics(const World& world);
  ~ArmKinematics();
  ArmKinematics(const ArmKinematics&) = delete;
  ArmKinematics& operator=(const ArmKinematics&) = delete;

  // Sets the 7 arm joints (fingers stay at the world's current values) and updates kinematics.
  void SetQ(const ArmVector& q);
  // Takes every joint position (fingers, objects) from a world of the same model, keeping the
  // arm's joints; SetQ updates the kinematics.
  void SyncPositions(const World& world);
  const ArmVector& q() const { return q_; }
  // The arm's joints: 6 or 7 (the entries of an ArmVector past them are 0).
  int dof() const { return dof_; }
  // The positions of the joints that are neither the arm's 7 nor free (the fingers), in model
  // order: with q, what places the capsules.
  std::vector<double> HandPositions() const;

  // Pose of the tool centre (`tcp` site): position and rotation in the world frame.
  Eigen::Vector3d ToolPosition() const;
  Eigen::Matrix3d ToolRotation() const;
  // Where the arm stands: the origin of the body its first joint's link hangs from (world frame).
  Eigen::Vector3d BasePosition() const;
  // 6x7 Jacobian of the tool centre: rows 0-2 linear, 3-5 angular (world frame).
  Eigen::Matrix<double, 6, kArmDof> ToolJacobian() const;
  // 3x7 Jacobian of a world point rigidly attached to `body`.
  ArmJacobian PointJacobian(int body, const Eigen::Vector3d& p_W) const;

  // Capsules of the arm's collision geometry and their current world end points.
  const std::vector<ArmCapsule>& capsules() const { return capsules_; }
  void CapsuleWorld(const ArmCapsule& c, Eigen::Vector3d* a_W, Eigen::Vector3d* b_W) const;

  const ArmLimits& limits() const { return limits_; }
  // The arm's home configuration (keyframe `home`).
  const ArmVector& home() const { return home_; }
  // Takes `q` as home instead (a home being searched for: control::FindLevelHomes).
  void SetHome(const ArmVector& q) { home_ = q; }

  // Every object of the world (free bodies) and the table top, as obstacle shapes at their
  // current poses in `world`. Cylinders become capsules spanning their height (conservative).
  static std::vector<ObstacleShape> Obstacles(const World& world);

 private:
  const mjModel* m_;
  mjData* d_ = nullptr;
  int tcp_site_ = -1;
  int base_body_ = 0;      // the body the first link hangs from
  int dof_ = kArmDof;      // the arm's joints
  std::vector<int> qpos_;  // qpos addresses of the arm's joints (chain order)
  std::vector<int> dofs_;  // dof addresses of the arm's joints
  ArmVector q_ = ArmVector::Zero();
  ArmVector home_ = ArmVector::Zero();
  ArmLimits limits_;
  std::vector<ArmCapsule> capsules_;
  mutable std::vector<mjtNum> jac_;      // 3 x nv scratch
  mutable std::vector<mjtNum> jac_rot_;  // 3 x nv scratch
};

}  // namespace qtree::sim
