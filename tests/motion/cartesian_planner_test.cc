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

// A vertical post at (x, y) of radius r, 30 cm tall.
sim::ObstacleShape Post(double x, double y, double r) {
  sim::ObstacleShape post;
  post.kind = sim::ObstacleShape::Kind::kCapsule;
  post.name = "post";
  post.a_W = Eigen::Vector3d(x, y, 0.0);
  post.b_W = Eigen::Vector3d(x, y, 0.3);
  post.radius = r;
  return post;
}

// A flat hand as wide as the Panda's (a capsule across the approach, 7 cm behind the tool, 15 cm
// long, 3 cm thick) beside a post: the arm's own capsule turns with the tool's heading, and hits
// a post 9 cm to its side that the Jaco2's round 4.5 cm volume passes.
TEST(HandVolume, TheArmsOwnCapsulesTurnWithTheToolsHeading) {
  const CartesianPlanner planner({Post(0.43, 0.09, 0.01)}, Options());
  HandVolume flat;
  flat.parts.push_back({"hand", {-0.07, -0.075, 0.0}, {-0.07, 0.075, 0.0}, 0.03, false});
  const ToolState facing{Eigen::Vector3d(0.5, 0.0, 0.1), 0.0};
  EXPECT_EQ(planner.Collides(facing, flat), std::optional<std::string>("post"));
  EXPECT_FALSE(planner.Collides(facing, HandVolume{}).has_value());  // the round volume is 4.5 cm
  // turned a quarter about the tool centre, the hand lies along the x axis, the post 9 cm off it
  const ToolState turned{Eigen::Vector3d(0.5, 0.0, 0.1), M_PI / 2.0};
  EXPECT_FALSE(planner.Collides(turned, flat).has_value());
  // turned, and 16 cm to the left: the hand's line (7 cm behind the tool) runs through the post
  EXPECT_EQ(planner.Collides(ToolState{Eigen::Vector3d(0.5, 0.16, 0.1), M_PI / 2.0}, flat),
            std::optional<std::string>("post"));
  EXPECT_NEAR(flat.HalfWidth(), 0.105, 1e-12);
  EXPECT_NEAR(flat.Back(), 0.07, 1e-12);
  EXPECT_DOUBLE_EQ(flat.Front(), 0.0);  // nothing ahead of the tool centre: 0, not behind it
}

// Near the object the fingers' capsules are left out (the STPIK check sees them), the hand's kept.
TEST(HandVolume, AtTheObjectTheFingersAreLeftToTheCheck) {
  const CartesianPlanner planner({Post(0.5, 0.05, 0.005)}, Options());
  HandVolume hand;
  hand.parts.push_back({"palm", {-0.1, 0.0, 0.0}, {-0.2, 0.0, 0.0}, 0.03, false});
  hand.parts.push_back({"finger", {0.0, 0.05, 0.0}, {-0.04, 0.05, 0.0}, 0.01, true});
  const ToolState at{Eigen::Vector3d(0.5, 0.0, 0.1), 0.0};
  EXPECT_EQ(planner.Collides(at, hand), std::optional<std::string>("post"));
  EXPECT_FALSE(planner.Collides(at, hand.AtTheObject()).has_value());
}

}  // namespace
}  // namespace qtree::motion
