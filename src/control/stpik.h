// Set-based task-priority inverse kinematics (the paper's Sect. 3.1, Eq. 6).
#pragma once

#include <Eigen/Dense>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "control/geometry.h"
#include "sim/arm_kinematics.h"

namespace qtree::control {

// Gains, thresholds and tolerances of the controller; defaults suit the Jaco2 at 500 Hz.
struct StpikOptions {
  double rate = 500.0;                 // control rate (Hz)
  double k_position = 10.0;            // end-effector position gain (1/s)
  double k_orientation = 10.0;         // end-effector orientation gain (1/s)
  double k_posture = 0.5;              // joint-posture gain toward home, lowest priority (1/s)
  double k_set = 10.0;                 // gain holding an active set-based task at its threshold (1/s)
  double joint_margin = 0.08;          // activation threshold inside each limited joint's range (rad)
  double continuous_range = 6.0;       // soft range |q| <= this on the continuous joints (rad)
  double self_threshold = 0.025;       // activation distance between non-adjacent links (m)
  double self_minimum = 0.002;         // below this the check reports a self-hit (m)
  double obstacle_threshold = 0.03;    // activation clearance to objects and the table (m)
  double obstacle_minimum = 0.005;     // below this the check reports a collision (m)
  double table_threshold = 0.012;      // activation clearance to the table top (m)
  double table_minimum = 0.002;        // below this the check reports a collision (m)
  double singular_threshold = 0.05;    // singular value under which damping grows
  double damping_max = 0.05;           // largest damping of the pseudo-inverse
  bool limit_speed = true;             // scale joint velocities to the published joint speeds
  bool pose_one_level = false;         // position and orientation share one level (else position
                                       // above orientation)
  double position_tolerance = 0.001;   // end of path: reached when within (m)
  double orientation_tolerance = 1.0;  // end of path: reached when within (deg)
  double path_position_tolerance = 0.01;   // along the path (m)
  double path_orientation_tolerance = 5.0;  // along the path (deg)
  double settle_time = 3.0;            // time allowed after the path to converge (s)


  // Each field once: visit(name, member, help); the cache key and the checks come from it.
  template <class V>
  static void Fields(V& v) {
    v("rate", &StpikOptions::rate, "control rate (Hz)");
    v("k_position", &StpikOptions::k_position, "end-effector position gain (1/s)");
    v("k_orientation", &StpikOptions::k_orientation, "end-effector orientation gain (1/s)");
    v("k_posture", &StpikOptions::k_posture, "joint-posture gain toward home (1/s)");
    v("k_set", &StpikOptions::k_set, "gain holding an active set-based task at its threshold (1/s)");
    v("joint_margin", &StpikOptions::joint_margin, "activation threshold inside each limited joint's range (rad)");
    v("continuous_range", &StpikOptions::continuous_range, "soft range on the continuous joints (rad)");
    v("self_threshold", &StpikOptions::self_threshold, "activation distance between non-adjacent links (m)");
    v("self_minimum", &StpikOptions::self_minimum, "below this the check reports a self-hit (m)");
    v("obstacle_threshold", &StpikOptions::obstacle_threshold, "activation clearance to objects and the table (m)");
    v("obstacle_minimum", &StpikOptions::obstacle_minimum, "below this the check reports a collision (m)");
    v("table_threshold", &StpikOptions::table_threshold, "activation clearance to the table top (m)");
    v("table_minimum", &StpikOptions::table_minimum, "below this the check reports a collision with the table (m)");
    v("singular_threshold", &StpikOptions::singular_threshold, "singular value under which damping grows");
    v("damping_max", &StpikOptions::damping_max, "largest damping of the pseudo-inverse");
    v("limit_speed", &StpikOptions::limit_speed, "scale joint velocities to the published joint speeds");
    v("pose_one_level", &StpikOptions::pose_one_level, "position and orientation share one priority level");
    v("position_tolerance", &StpikOptions::position_tolerance, "end of path: reached when within (m)");
    v("orientation_tolerance", &StpikOptions::orientation_tolerance, "end of path: reached when within (deg)");
    v("path_position_tolerance", &StpikOptions::path_position_tolerance, "along the path (m)");
    v("path_orientation_tolerance", &StpikOptions::path_orientation_tolerance, "along the path (deg)");
    v("settle_time", &StpikOptions::settle_time, "time allowed after the path to converge (s)");
  }
  // Throws InputError naming the first bad field.
  void Validate() const;
  // Reads the keys present in a YAML map (unknown keys are refused), then validates.
  static StpikOptions FromYaml(const YAML::Node& node, const std::string& file);
};

// A desired end-effector pose and its velocity (world frame).
struct PoseTarget {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // linear velocity feed-forward (m/s)
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // angular velocity feed-forward (rad/s)
};

// The two ends of a distance task: an arm capsule and what it is kept clear of (another
// capsule of the arm, an object, the table).
struct DistancePair {
  std::string link;   // "link_4_col"
  std::string other;  // "O3", "hand_col", "table"
  std::string Name() const { return link + "/" + other; }  // "link_4_col/O3"
};

// Which set-based tasks were in the hierarchy at a step.
struct ActiveTasks {
  std::vector<int> joints;               // joint indices 0..6 held at a limit threshold
  std::vector<DistancePair> distances;
  bool empty() const { return joints.empty() && distances.empty(); }
  std::string Describe() const;
};

// The result of one solve.
struct StepResult {
  sim::ArmVector qdot = sim::ArmVector::Zero();  // rad/s
  ActiveTasks active;
  double min_self_distance = 1e9;      // m, over the pairs measured
  double min_obstacle_distance = 1e9;  // m
  DistancePair closest_obstacle;       // the pair of the smallest clearance
  double position_error = 0.0;         // m
  double orientation_error = 0.0;      // rad
};

// The sphere an obstacle is first tested by (false for a plane, which is always measured).
bool ObstacleBound(const sim::ObstacleShape& o, Eigen::Vector3d* centre, double* radius);

// Damped pseudo-inverse whose damping grows only when the smallest singular value falls under
// `threshold` (to `damping_max` at zero).
Eigen::MatrixXd DampedPinv(const Eigen::MatrixXd& a, double threshold, double damping_max);

// The hierarchy: joint limits > self-hit and obstacle clearance (set-based, active only when
// needed) > end-effector position > orientation > posture. Solves Eq. 6.
class Stpik {
 public:
  Stpik(sim::ArmKinematics* kinematics, StpikOptions options);

  // Obstacles for the clearance tasks (objects and table, world frame); names in `ignore`
  // (e.g. the object being grasped) are skipped.
  void SetObstacles(std::vector<sim::ObstacleShape> obstacles, std::set<std::string> ignore = {});

  // Joint velocities at q toward the target (sets the kinematics to q).
  StepResult Solve(const sim::ArmVector& q, const PoseTarget& target);

  const StpikOptions& options() const { return options_; }
  sim::ArmKinematics* kinematics() { return kin_; }
  const sim::ArmKinematics* kinematics() const { return kin_; }
  // The obstacles of the clearance tasks (those not ignored), in SetObstacles' order.
  const std::vector<sim::ObstacleShape>& obstacles() const { return obstacles_; }

  // Tasks are considered when within this of their threshold (rad or m).
  static constexpr double kHorizon = 0.05;
  // An obstacle (not the table) whose bounding sphere stays farther than this from every
  // capsule's is skipped by the solve: it changes only the reported smallest clearance.
  double ObstacleReach() const { return options_.obstacle_threshold + kHorizon; }

 private:
  // A scalar set-based task near its threshold: value, lower threshold and Jacobian row.
  struct SetTask {
    int level;  // 0 joint limits, 1 distances
    double value;
    double threshold;
    bool upper;  // the threshold bounds the value from above (joint upper limits)
    Eigen::Matrix<double, 1, sim::kArmDof> row;
    int joint = -1;
    DistancePair pair;
  };
  // The set-based tasks near their thresholds at the kinematics' configuration.
  void CollectSetTasks(StepResult* result, std::vector<SetTask>* tasks);
  void CollectJointTasks(std::vector<SetTask>* tasks) const;
  void CollectSelfTasks(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                        StepResult* result, std::vector<SetTask>* tasks) const;
  void CollectClearanceTasks(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                             StepResult* result, std::vector<SetTask>* tasks) const;
  sim::ArmVector SolveHierarchy(const std::vector<const SetTask*>& active,
                                const Eigen::Matrix<double, 6, sim::kArmDof>& J_tool,
                                const Eigen::Matrix<double, 6, 1>& xdot_tool,
                                const sim::ArmVector& q) const;

  sim::ArmKinematics* kin_;  // not owned
  StpikOptions options_;
  std::vector<sim::ObstacleShape> obstacles_;
  std::vector<std::pair<int, int>> self_pairs_;  // capsule index pairs that may touch
};

}  // namespace qtree::control
