// The search over grasps and destinations with scripted stages: no MuJoCo model, no planner.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "motion/stages.h"

namespace qtree::motion {
namespace {

// Stages whose answers are scripted per grasp (by index, its yaw) and per destination, and
// which log every call in order.
class ScriptedStages : public RelocationStages {
 public:
  explicit ScriptedStages(int grasps) : grasps_(grasps) {}

  // What each stage answers; unset entries pass.
  std::map<int, std::optional<std::vector<std::string>>> corridor;  // by grasp
  std::map<int, Refusal> approach_plan, approach_check;              // by grasp
  std::map<std::pair<int, int>, Refusal> transfer_plan, transfer_check, execution;  // by grasp, destination
  // the carries round the base there are (by grasp, destination), and their checks' refusals
  std::set<std::pair<int, int>> around;
  std::map<std::pair<int, int>, Refusal> around_check;
  std::vector<std::string> log;

  std::vector<GraspCandidate> Grasps() override {
    log.push_back("grasps");
    std::vector<GraspCandidate> out(grasps_);
    for (int i = 0; i < grasps_; ++i) out[i].yaw = i;
    return out;
  }
  std::optional<std::vector<std::string>> Corridor(const GraspCandidate& g) override {
    log.push_back("corridor " + Name(g));
    auto it = corridor.find(Index(g));
    return it == corridor.end() ? std::vector<std::string>{} : it->second;
  }
  StageResult<ToolPaths> PlanApproach(const GraspCandidate& g) override {
    log.push_back("plan_approach " + Name(g));
    return Answer<ToolPaths>(approach_plan, Index(g));
  }
  StageResult<CheckedMove> CheckApproach(const ToolPaths& paths) override {
    log.push_back("check_approach " + std::to_string(paths.phases.size()));
    return Answer<CheckedMove>(approach_check, current_);
  }
  StageResult<ToolPaths> PlanTransfer(const GraspCandidate& g, const Destination& d) override {
    log.push_back("plan_transfer " + Name(g) + " " + Name(d));
    return Answer<ToolPaths>(transfer_plan, std::make_pair(Index(g), Index(d)));
  }
  std::optional<ToolPaths> PlanTransferAround(const GraspCandidate& g, const Destination& d) override {
    log.push_back("plan_around " + Name(g) + " " + Name(d));
    if (around.count({Index(g), Index(d)}) == 0) return std::nullopt;
    ToolPaths arc;
    arc.phases.resize(3);  // marks the carry round the base for CheckTransfer
    return arc;
  }
  StageResult<CheckedMove> CheckTransfer(const CheckedMove&, const ToolPaths& paths, const Destination& d) override {
    const bool arc = paths.phases.size() == 3;
    log.push_back((arc ? "check_around " : "check_transfer ") + Name(d));
    return Answer<CheckedMove>(arc ? around_check : transfer_check, std::make_pair(current_, Index(d)));
  }
  std::optional<Refusal> Execute(const GraspCandidate& g, const CheckedMove&, const CheckedMove&,
                                 const Destination& d, std::vector<sim::ArmVector>* trajectory) override {
    log.push_back("execute " + Name(g) + " " + Name(d));
    auto it = execution.find({Index(g), Index(d)});
    if (it != execution.end()) return it->second;
    trajectory->assign(3, sim::ArmVector::Zero());
    return std::nullopt;
  }
  void SetDown(const Destination& d) override { log.push_back("set_down " + Name(d)); }

  int Count(const std::string& prefix) const {
    int n = 0;
    for (const std::string& l : log) n += l.rfind(prefix, 0) == 0;
    return n;
  }

 private:
  static int Index(const GraspCandidate& g) { return static_cast<int>(g.yaw); }
  static int Index(const Destination& d) { return static_cast<int>(d[0]); }
  static std::string Name(const GraspCandidate& g) { return "g" + std::to_string(Index(g)); }
  static std::string Name(const Destination& d) { return "d" + std::to_string(Index(d)); }
  template <class T, class Key>
  StageResult<T> Answer(const std::map<Key, Refusal>& script, const Key& key) {
    if constexpr (std::is_same_v<Key, int>) current_ = key;
    auto it = script.find(key);
    if (it != script.end()) return StageResult<T>::Refused(it->second);
    return StageResult<T>::Ok(T{});
  }
  int grasps_;
  int current_ = 0;  // the grasp whose approach was planned last
};

const std::vector<Destination> kThreeSlots = {{0, 0}, {1, 0}, {2, 0}};

Refusal PhysicsRefusal(const char* detail) {
  return {RelocationStatus::kGraspSlipped, Stage::kPhysics, detail, {}};
}

TEST(RelocationSearch, ExecutionsStopAtThePhysicsAttemptCap) {
  ScriptedStages stages(3);
  for (int g = 0; g < 3; ++g) {
    for (int d = 0; d < 3; ++d) stages.execution[{g, d}] = PhysicsRefusal("slipped");
  }
  const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {true, 2});
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(stages.Count("execute"), 2);
  EXPECT_EQ(r.status, RelocationStatus::kGraspSlipped);
  EXPECT_EQ(r.refused_at, Stage::kPhysics);
  EXPECT_EQ(r.detail, "slipped");
  // a slip is the grip's: the first destination of the first two grasps, then nothing more
  // is planned
  EXPECT_EQ(stages.Count("execute g0"), 1);
  EXPECT_EQ(stages.log.back(), "execute g1 d0");
  EXPECT_EQ(stages.Count("plan_approach"), 2);
}

// A grip that failed in physics fails wherever the object goes: the next attempt takes the next
// grasp. A collision at the set-down is the destination's: the same grasp tries the next one.
TEST(RelocationSearch, AFailedGripTriesTheNextGraspACollisionTheNextDestination) {
  for (const RelocationStatus grip : {RelocationStatus::kGraspSlipped, RelocationStatus::kGraspFailed,
                                      RelocationStatus::kMisplaced}) {
    ScriptedStages stages(2);
    stages.execution[{0, 0}] = {grip, Stage::kPhysics, "grip", {}};
    const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {true, 2});
    ASSERT_TRUE(r.feasible) << StatusName(grip);
    EXPECT_DOUBLE_EQ(r.approach_yaw, 1.0);
    EXPECT_EQ(r.destination, (Destination{0, 0}));
    EXPECT_EQ(stages.Count("plan_transfer g0"), 1);
  }
  ScriptedStages stages(2);
  stages.execution[{0, 0}] = {RelocationStatus::kCollision, Stage::kPhysics, "set-down: the arm touched B", {}};
  const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {true, 2});
  ASSERT_TRUE(r.feasible);
  EXPECT_DOUBLE_EQ(r.approach_yaw, 0.0);
  EXPECT_EQ(r.destination, (Destination{1, 0}));
  EXPECT_EQ(stages.Count("plan_approach"), 1);
}

// A move that passed planning and the check but failed in physics says why, even when later
// approaches were refused earlier (their refusals come last).
TEST(RelocationSearch, APhysicsRefusalIsReportedOverLaterEarlierStageOnes) {
  ScriptedStages stages(2);
  stages.execution[{0, 0}] = PhysicsRefusal("slipped 9 mm");
  for (int d = 1; d < 3; ++d) stages.transfer_check[{0, d}] = {RelocationStatus::kCollision, Stage::kCheck, "hit", {}};
  stages.approach_check[1] = {RelocationStatus::kNoIk, Stage::kCheck, "lost", {}};
  const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {true, 2});
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(stages.Count("execute"), 1);
  EXPECT_EQ(r.status, RelocationStatus::kGraspSlipped);
  EXPECT_EQ(r.refused_at, Stage::kPhysics);
  EXPECT_EQ(r.detail, "slipped 9 mm");
}

TEST(RelocationSearch, DestinationsAreTriedInOrderForEachGraspThenTheNextGrasp) {
  ScriptedStages stages(2);
  stages.transfer_plan[{0, 0}] = {RelocationStatus::kNoPath, Stage::kPlanning, "no carry", {}};
  stages.transfer_check[{0, 1}] = {RelocationStatus::kCollision, Stage::kCheck, "hit", {}};
  stages.transfer_plan[{0, 2}] = {RelocationStatus::kNoPath, Stage::kPlanning, "no carry", {}};
  const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {true, 2});
  ASSERT_TRUE(r.feasible);
  const std::vector<std::string> expected = {
      "grasps", "corridor g0", "plan_approach g0", "check_approach 0",
      "plan_transfer g0 d0", "plan_around g0 d0", "plan_transfer g0 d1", "check_transfer d1",
      "plan_around g0 d1", "plan_transfer g0 d2", "plan_around g0 d2",  // no arc round the base there
      "corridor g1", "plan_approach g1", "check_approach 0",
      "plan_transfer g1 d0", "check_transfer d0", "execute g1 d0"};
  EXPECT_EQ(stages.log, expected);
  EXPECT_EQ(r.destination, (Destination{0, 0}));
  EXPECT_DOUBLE_EQ(r.approach_yaw, 1.0);
  EXPECT_EQ(r.trajectory.size(), 3u);
  EXPECT_EQ(r.status, RelocationStatus::kFeasible);
  EXPECT_EQ(r.refused_at, Stage::kNone);
}

// A carry refused (planned or checked) is tried again round the base where there is such an arc:
// the move then goes that way; an arc refused too leaves the first carry's refusal as the answer.
TEST(RelocationSearch, ARefusedCarryIsTriedRoundTheBaseAndTheFirstRefusalIsKept) {
  const Refusal lost{RelocationStatus::kSelfCollision, Stage::kCheck, "carry: path lost", {}};
  ScriptedStages stages(1);
  stages.transfer_check[{0, 0}] = lost;
  stages.transfer_plan[{0, 1}] = {RelocationStatus::kNoPath, Stage::kPlanning, "no carry", {}};
  stages.around = {{0, 0}, {0, 1}};
  stages.around_check[{0, 0}] = {RelocationStatus::kCollision, Stage::kCheck, "arc: hit O2", {}};
  const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {false, 2});
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.destination, (Destination{1, 0}));  // d0 refused both ways, d1 by its arc
  EXPECT_EQ(stages.log, (std::vector<std::string>{"grasps", "corridor g0", "plan_approach g0", "check_approach 0",
                                                   "plan_transfer g0 d0", "check_transfer d0", "plan_around g0 d0",
                                                   "check_around d0", "plan_transfer g0 d1", "plan_around g0 d1",
                                                   "check_around d1", "set_down d1"}));
  ScriptedStages one(1);
  one.transfer_check[{0, 0}] = lost;
  one.around = {{0, 0}};
  one.around_check[{0, 0}] = {RelocationStatus::kCollision, Stage::kCheck, "arc: hit O2", {}};
  const Relocation refused = SearchRelocation(one, {{0, 0}}, {}, {false, 2});
  EXPECT_FALSE(refused.feasible);
  EXPECT_EQ(refused.status, RelocationStatus::kSelfCollision);
  EXPECT_EQ(refused.detail, "carry: path lost");
}

TEST(RelocationSearch, WithoutPhysicsTheFirstCheckedMoveIsSetDown) {
  ScriptedStages stages(2);
  stages.approach_check[0] = {RelocationStatus::kJointLimit, Stage::kCheck, "joint_4", {}};
  const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {false, 2});
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(stages.Count("execute"), 0);
  EXPECT_EQ(stages.log.back(), "set_down d0");
  EXPECT_DOUBLE_EQ(r.approach_yaw, 1.0);
}

TEST(RelocationSearch, SettledObjectsAreDroppedFromTheBlockers) {
  ScriptedStages stages(4);
  stages.corridor[0] = std::vector<std::string>{"A"};
  stages.corridor[1] = std::vector<std::string>{"C", "B"};
  stages.approach_check[2] = {RelocationStatus::kNoIk, Stage::kCheck, "held by D and A", {"D", "A"}};
  stages.corridor[3] = std::vector<std::string>{"B", "C", "E"};  // a superset: not minimal
  const Relocation r = SearchRelocation(stages, kThreeSlots, {"A"}, {true, 2});
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.blockers, (std::vector<std::vector<std::string>>{{"B", "C"}}));
  EXPECT_EQ(r.status, RelocationStatus::kOccluded);
  EXPECT_EQ(r.refused_at, Stage::kCheck);  // the last refusal's stage
  EXPECT_EQ(r.detail, "held by D and A");
  EXPECT_EQ(stages.Count("plan_approach"), 1);  // only the grasp whose corridor was clear
}

TEST(RelocationSearch, AnApproachBlockedOnlyBySettledObjectsIsRefusedWithItsOwnReason) {
  ScriptedStages stages(2);
  stages.corridor[0] = std::vector<std::string>{"A"};
  stages.approach_plan[1] = {RelocationStatus::kNoPath, Stage::kPlanning, "no path to the pre-grasp", {}};
  const Relocation r = SearchRelocation(stages, kThreeSlots, {"A"}, {true, 2});
  EXPECT_TRUE(r.blockers.empty());
  EXPECT_EQ(r.status, RelocationStatus::kNoPath);
  EXPECT_EQ(r.refused_at, Stage::kPlanning);
}

TEST(RelocationSearch, TableBlockedCorridorsAloneMeanNoGrasp) {
  ScriptedStages stages(3);
  for (int g = 0; g < 3; ++g) stages.corridor[g] = std::nullopt;
  const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {true, 2});
  EXPECT_EQ(r.status, RelocationStatus::kNoGrasp);
  EXPECT_EQ(r.detail, "every side grasp would put the hand on the table: the object is too low for it");
  EXPECT_EQ(stages.Count("plan_approach"), 0);
}

TEST(RelocationSearch, NoDestinationMeansNoPlaceWithoutCallingAStage) {
  ScriptedStages stages(3);
  const Relocation r = SearchRelocation(stages, {}, {}, {true, 2});
  EXPECT_EQ(r.status, RelocationStatus::kNoPlace);
  EXPECT_TRUE(stages.log.empty());
}

TEST(RelocationSearch, EveryStageIsTimed) {
  ScriptedStages stages(1);
  const Relocation r = SearchRelocation(stages, kThreeSlots, {}, {true, 2});
  ASSERT_TRUE(r.feasible);
  EXPECT_GE(r.timing.total, r.timing.grasps + r.timing.planning + r.timing.stpik_check + r.timing.physics);
  EXPECT_GT(r.timing.total, 0.0);
}

// A check that passes only paths slower than `fastest` (s): the brisk timing fails it.
control::TrackResult PassesAtLeast(const control::CartesianPath& path, double fastest, int* calls) {
  ++*calls;
  control::TrackResult r;
  r.status = path.duration() >= fastest ? control::TrackStatus::kOk : control::TrackStatus::kTrackingError;
  return r;
}

TEST(CheckAtSpeeds, ABriskFailureIsRetimedCarefully) {
  const std::vector<ToolState> states = {{Eigen::Vector3d(0.4, 0, 0), 0.0}};
  const Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d R0 = SideGraspRotation(0.0);
  const std::vector<ToolSpeed> speeds = {{0.2, 0.3}, {0.1, 0.2}};
  auto timed = [&](const ToolSpeed& s) { return PathThrough(p0, R0, states, s); };
  // 0.4 m at 0.2 m/s mean: 1.875 * 2 s = 3.75 s; at 0.1 m/s: 7.5 s
  int calls = 0;
  const CheckedPhase careful = CheckAtSpeeds(
      speeds, timed, [&](const control::CartesianPath& p) { return PassesAtLeast(p, 5.0, &calls); }, {}, 0.5);
  EXPECT_TRUE(careful.check.ok());
  EXPECT_EQ(calls, 2);
  EXPECT_NEAR(careful.path.duration(), 7.5, 1e-9);

  calls = 0;
  const CheckedPhase brisk = CheckAtSpeeds(
      speeds, timed, [&](const control::CartesianPath& p) { return PassesAtLeast(p, 1.0, &calls); }, {}, 0.5);
  EXPECT_TRUE(brisk.check.ok());
  EXPECT_EQ(calls, 1);
  EXPECT_NEAR(brisk.path.duration(), 3.75, 1e-9);

  calls = 0;
  const CheckedPhase neither = CheckAtSpeeds(
      speeds, timed, [&](const control::CartesianPath& p) { return PassesAtLeast(p, 10.0, &calls); }, {}, 0.5);
  EXPECT_FALSE(neither.check.ok());  // the careful timing's failure is the one kept
  EXPECT_EQ(calls, 2);
  EXPECT_NEAR(neither.path.duration(), 7.5, 1e-9);
}

// A check that passes every path, the brisk one with the tool `brisk_error` (m) off its path,
// the careful one on it; it fails the careful one when `careful_fails`.
control::TrackResult PassesOff(const control::CartesianPath& path, double brisk_error, bool careful_fails) {
  control::TrackResult r;
  const bool brisk = path.duration() < 5.0;
  r.status = !brisk && careful_fails ? control::TrackStatus::kTrackingError : control::TrackStatus::kOk;
  r.max_position_error = brisk ? brisk_error : 0.001;
  return r;
}

TEST(CheckAtSpeeds, ABriskTimingFarOffItsPathIsRetimedAndKeptIfNothingSlowerPasses) {
  const std::vector<ToolState> states = {{Eigen::Vector3d(0.4, 0, 0), 0.0}};
  const Eigen::Matrix3d R0 = SideGraspRotation(0.0);
  const std::vector<ToolSpeed> speeds = {{0.2, 0.3}, {0.1, 0.2}};
  auto timed = [&](const ToolSpeed& s) { return PathThrough(Eigen::Vector3d::Zero(), R0, states, s); };
  control::StpikOptions o;
  o.path_position_tolerance = 0.03;
  auto with = [&](double error, bool careful_fails) {
    return CheckAtSpeeds(speeds, timed, [&](const control::CartesianPath& p) { return PassesOff(p, error, careful_fails); },
                         o, 0.5);
  };
  EXPECT_NEAR(with(0.014, false).path.duration(), 3.75, 1e-9);  // within half the 30 mm: brisk
  const CheckedPhase retimed = with(0.029, false);                // a joint at its limit: 29 mm
  EXPECT_TRUE(retimed.check.ok());
  EXPECT_NEAR(retimed.path.duration(), 7.5, 1e-9);
  const CheckedPhase kept = with(0.029, true);  // the careful timing fails: the brisk one stands
  EXPECT_TRUE(kept.check.ok());
  EXPECT_NEAR(kept.path.duration(), 3.75, 1e-9);
  EXPECT_DOUBLE_EQ(kept.check.max_position_error, 0.029);
}

TEST(MinimalSets, DropsSupersetsAndDuplicates) {
  const auto sets = MinimalSets({{"B", "A"}, {"A"}, {"C", "D"}, {"D", "C", "E"}, {"A", "A"}});
  EXPECT_EQ(sets, (std::vector<std::vector<std::string>>{{"A"}, {"C", "D"}}));
}

}  // namespace
}  // namespace qtree::motion
