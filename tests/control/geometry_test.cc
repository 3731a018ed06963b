// Tests for geometry.
#include "control/geometry.h"

#include <gtest/gtest.h>

namespace qtree::control {
namespace {

using Eigen::Vector3d;

TEST(Geometry, CapsuleCapsuleParallelAndCrossing) {
  const Proximity p = CapsuleCapsule(Vector3d(0, 0, 0), Vector3d(1, 0, 0), 0.1, Vector3d(0.5, 1, 0),
                                     Vector3d(0.5, 2, 0), 0.2);
  EXPECT_NEAR(p.distance, 1.0 - 0.3, 1e-12);
  EXPECT_NEAR(p.normal.y(), -1.0, 1e-12);  // from the second capsule toward the first
  EXPECT_NEAR(p.p1.y(), 0.1, 1e-12);  // on the first capsule's surface, facing the second
  const Proximity cross = CapsuleCapsule(Vector3d(-1, 0, 0), Vector3d(1, 0, 0), 0.05,
                                         Vector3d(0, -1, 0.3), Vector3d(0, 1, 0.3), 0.05);
  EXPECT_NEAR(cross.distance, 0.2, 1e-12);
  EXPECT_NEAR(cross.p1.z(), 0.05, 1e-12);
  EXPECT_NEAR(cross.p2.z(), 0.25, 1e-12);
}

TEST(Geometry, CapsuleAgainstBoxAndPlane) {
  sim::ObstacleShape box;
  box.kind = sim::ObstacleShape::Kind::kBox;
  box.a_W = Vector3d(0, 0, 0);
  box.half = Vector3d(0.1, 0.1, 0.1);
  const Proximity p = CapsuleObstacle(Vector3d(-1, 0.3, 0), Vector3d(1, 0.3, 0), 0.05, box);
  EXPECT_NEAR(p.distance, 0.3 - 0.1 - 0.05, 1e-6);
  EXPECT_NEAR(p.p2.y(), 0.1, 1e-6);
  const Proximity inside = CapsuleObstacle(Vector3d(-1, 0, 0), Vector3d(1, 0, 0), 0.05, box);
  EXPECT_LT(inside.distance, 0.0);
  sim::ObstacleShape plane;
  plane.kind = sim::ObstacleShape::Kind::kPlane;
  plane.height = 0.7;
  const Proximity above = CapsuleObstacle(Vector3d(0, 0, 0.8), Vector3d(0, 0, 1.2), 0.04, plane);
  EXPECT_NEAR(above.distance, 0.06, 1e-12);
}

}  // namespace
}  // namespace qtree::control
