// Distances between the primitives the set-based tasks use, with witness points.
#pragma once

#include <Eigen/Dense>

#include "sim/arm_kinematics.h"

namespace qtree::control {

// The closest points of two shapes and their distance (negative when they overlap).
struct Proximity {
  double distance = 0.0;  // m
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();  // witness on the first shape's surface
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();  // witness on the second
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // from the second shape to the first
};

// Closest points of segments [a0, a1] and [b0, b1]: parameters s, t in [0, 1].
void ClosestSegmentSegment(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                           const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double* s,
                           double* t);

// Capsule (segment a0-a1, radius ra) against capsule (b0-b1, rb).
Proximity CapsuleCapsule(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double ra,
                         const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double rb);

// Capsule against an obstacle shape (capsule, box or horizontal plane).
Proximity CapsuleObstacle(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double ra,
                          const sim::ObstacleShape& obstacle);

}  // namespace qtree::control
