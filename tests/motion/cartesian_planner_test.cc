// Tests for cartesian_planner.
#include "motion/cartesian_planner.h"

#include <gtest/gtest.h>

namespace qtree::motion {
namespace {

std::vector<sim::ObstacleShape> Wall() {
  sim::ObstacleShape table;
  table.kind = sim::ObstacleShape::Kind::kPlane;
  table.name = "table_top";
  table.height = 0.0;
  sim::ObstacleShape box;
  box.kind = sim::ObstacleShape::Kind::kBox;
  box.name = "wall";
  box.a_W = Eigen::Vector3d(0.5, 0.0, 0.15);
  box.half = Eigen::Vector3d(0.02, 0.25, 0.15);
  return {table, box};
}

PlannerOptions Options() {
  PlannerOptions o;
  o.lo = Eigen::Vector3d(0.0, -0.6, 0.05);
  o.hi = Eigen::Vector3d(1.0, 0.6, 0.6);
  return o;
}

TEST(CartesianPlanner, FindsADeterministicPathAroundAWall) {
  const CartesianPlanner planner(Wall(), Options());
  const ToolState start{Eigen::Vector3d(0.3, 0.0, 0.1), 0.0}, goal{Eigen::Vector3d(0.9, 0.0, 0.1), 0.0};
  HandVolume hand;
  ASSERT_FALSE(planner.SegmentValid(start, goal, hand));
  const PlanResult a = planner.Plan(start, goal, hand);
  ASSERT_EQ(a.status, PlanStatus::kOk);
  ASSERT_GE(a.waypoints.size(), 3u);
  for (size_t i = 1; i < a.waypoints.size(); ++i) {
    EXPECT_TRUE(planner.SegmentValid(a.waypoints[i - 1], a.waypoints[i], hand));
  }
  const PlanResult b = planner.Plan(start, goal, hand);
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (size_t i = 0; i < a.waypoints.size(); ++i) {
    EXPECT_EQ(a.waypoints[i].p, b.waypoints[i].p);
    EXPECT_EQ(a.waypoints[i].yaw, b.waypoints[i].yaw);
  }
}

TEST(CartesianPlanner, ReportsWhatBlocksTheGoal) {
  const CartesianPlanner planner(Wall(), Options());
  const PlanResult r = planner.Plan(ToolState{Eigen::Vector3d(0.3, 0.0, 0.1), 0.0},
                                    ToolState{Eigen::Vector3d(0.52, 0.0, 0.1), 0.0}, HandVolume{});
  EXPECT_EQ(r.status, PlanStatus::kGoalInvalid);
  EXPECT_EQ(r.blocking, "wall");
}

}  // namespace
}  // namespace qtree::motion
