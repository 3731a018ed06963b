// Relocating one object.
#include "motion/relocator.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <optional>

#include "control/geometry.h"
#include "control/tracker.h"
#include "sim/arm_kinematics.h"
#include "sim/settle.h"

namespace qtree::motion {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Obstacles without the named ones.
std::vector<sim::ObstacleShape> Without(const std::vector<sim::ObstacleShape>& all,
                                        const std::set<std::string>& names) {
  std::vector<sim::ObstacleShape> out;
  for (const sim::ObstacleShape& o : all) {
    if (names.count(o.name) == 0) out.push_back(o);
  }
  return out;
}

// A timed path through tool states, starting from a full pose; each segment's duration
// follows from its length and turn at the given mean speeds.
control::CartesianPath PathThrough(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                                   const std::vector<ToolState>& states, double v, double w) {
  std::vector<control::Waypoint> wps;
  wps.push_back({0.0, p0, Eigen::Quaterniond(R0)});
  double t = 0.0;
  for (const ToolState& s : states) {
    const Eigen::Quaterniond q(SideGraspRotation(s.yaw));
    const double d = (s.p - wps.back().p).norm();
    const double a = wps.back().q.angularDistance(q);
    if (d < 1e-6 && a < 1e-6) continue;
    t += std::max({0.3, 1.875 * d / v, 1.875 * a / w});
    wps.push_back({t, s.p, q});
  }
  return control::CartesianPath(wps);
}

// A phase's timed path and the STPIK check's verdict on it.
struct TimedPath {
  control::CartesianPath path;
  control::TrackResult check;
};

RelocationStatus ReasonOf(control::TrackStatus s) {
  switch (s) {
    case control::TrackStatus::kOk: return RelocationStatus::kFeasible;
    case control::TrackStatus::kJointLimit: return RelocationStatus::kJointLimit;
    case control::TrackStatus::kSelfCollision: return RelocationStatus::kSelfCollision;
    case control::TrackStatus::kCollision: return RelocationStatus::kCollision;
    case control::TrackStatus::kContact: return RelocationStatus::kCollision;
    case control::TrackStatus::kTrackingError:
    case control::TrackStatus::kNotReached: return RelocationStatus::kNoIk;
  }
  return RelocationStatus::kNoIk;
}

// The objects named in a failure's active tasks ("link_4_col/O3, finger_1_col/O2 ..." -> O3, O2),
// keeping only names of the scene's objects.
std::vector<std::string> ObstaclesIn(const std::string& reason, const scene::SceneSpec& scene) {
  std::vector<std::string> out;
  size_t at = 0;
  while ((at = reason.find('/', at)) != std::string::npos) {
    size_t end = at + 1;
    while (end < reason.size() && (std::isalnum(static_cast<unsigned char>(reason[end])) ||
                                   reason[end] == '_' || reason[end] == '-')) {
      ++end;
    }
    const std::string name = reason.substr(at + 1, end - at - 1);
    if (scene.Find(name) != nullptr && std::find(out.begin(), out.end(), name) == out.end()) {
      out.push_back(name);
    }
    at = end;
  }
  return out;
}

// Finger bodies touching the object.
std::set<std::string> FingersOn(const sim::World& world, const std::string& object) {
  std::set<std::string> fingers;
  for (const sim::Contact& c : world.Contacts()) {
    if (c.body1 == object && c.body2.rfind("finger", 0) == 0) fingers.insert(c.body2);
    if (c.body2 == object && c.body1.rfind("finger", 0) == 0) fingers.insert(c.body1);
  }
  return fingers;
}

// The objects other than `object` that no arm capsule (fingers included) and no carried
// object (a vertical capsule around the tool: `below` and `above` it, `radius` wide) comes
// within `margin` of, at any configuration of the checked joint paths sampled every `stride`
// steps. Physics fixes them in place (WithFixed): they cannot take part in the move.
std::vector<std::string> OutOfReach(const sim::World& world, sim::ArmKinematics& kin, const std::string& object,
                                    double radius, double below, double above,
                                    const std::vector<const control::TrackResult*>& paths, double margin,
                                    int stride = 5) {
  std::vector<sim::ObstacleShape> shapes;
  for (const sim::ObstacleShape& o : sim::ArmKinematics::Obstacles(world)) {
    if (o.kind != sim::ObstacleShape::Kind::kPlane && o.name != object) shapes.push_back(o);
  }
  std::vector<bool> near(shapes.size(), false);
  const sim::ArmVector q_saved = kin.q();
  auto visit = [&](const sim::ArmVector& q) {
    kin.SetQ(q);
    const Eigen::Vector3d tool = kin.ToolPosition();
    const Eigen::Vector3d carried_a = tool - below * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d carried_b = tool + above * Eigen::Vector3d::UnitZ();
    for (size_t k = 0; k < shapes.size(); ++k) {
      if (near[k]) continue;
      near[k] = control::CapsuleObstacle(carried_a, carried_b, radius, shapes[k]).distance < margin;
      for (size_t c = 0; c < kin.capsules().size() && !near[k]; ++c) {
        Eigen::Vector3d a, b;
        kin.CapsuleWorld(kin.capsules()[c], &a, &b);
        near[k] = control::CapsuleObstacle(a, b, kin.capsules()[c].radius, shapes[k]).distance < margin;
      }
    }
  };
  for (const control::TrackResult* path : paths) {
    for (size_t i = 0; i < path->q.size(); i += stride) visit(path->q[i]);
    if (!path->q.empty()) visit(path->q.back());
  }
  kin.SetQ(q_saved);
  std::vector<std::string> far;
  for (size_t k = 0; k < shapes.size(); ++k) {
    if (!near[k]) far.push_back(shapes[k].name);
  }
  return far;
}

// The scene with the named objects fixed where they stand in `world` (no free joint).
scene::SceneSpec WithFixed(const scene::SceneSpec& scene, const sim::World& world,
                           const std::vector<std::string>& names) {
  scene::SceneSpec out = scene;
  std::vector<scene::ObjectSpec*> objects = {&out.target};
  for (scene::ObjectSpec& o : out.obstacles) objects.push_back(&o);
  for (scene::ObjectSpec* o : objects) {
    if (std::find(names.begin(), names.end(), o->name) == names.end()) continue;
    const int b = world.BodyId(o->name);
    const std::array<double, 3> p = world.BodyPosition(b);
    const std::array<double, 4> q = world.BodyQuat(b);
    o->fixed = true;
    o->fixed_pose = {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
  }
  return out;
}

}  // namespace

std::vector<std::array<double, 2>> FreeDestinations(const sim::World& world, const scene::SceneSpec& scene,
                                                    const std::string& object) {
  if (object == scene.target.name) return {scene.target_place};
  const scene::ObjectSpec* spec = scene.Find(object);
  const double r = spec != nullptr ? spec->FootprintRadius() : 0.0;
  std::vector<std::array<double, 2>> out;
  for (const std::array<double, 2>& slot : scene.zone.slots) {
    bool taken = false;
    for (const scene::ObjectSpec* o : scene.Objects()) {
      if (o->name == object) continue;
      const auto p = world.BodyPosition(world.BodyId(o->name));
      taken = taken || std::hypot(p[0] - slot[0], p[1] - slot[1]) < r + o->FootprintRadius() + kSlotGap;
    }
    if (!taken) out.push_back(slot);
  }
  return out;
}

std::map<std::string, std::array<double, 3>> ObjectPositions(const sim::World& world,
                                                             const scene::SceneSpec& scene) {
  std::map<std::string, std::array<double, 3>> out;
  for (const scene::ObjectSpec* o : scene.Objects()) out[o->name] = world.BodyPosition(world.BodyId(o->name));
  return out;
}

RelocationStatus JudgeOutcome(const sim::World& world, const std::string& object,
                         const std::map<std::string, std::array<double, 3>>& start,
                         double peak_z, const std::array<double, 2>& destination,
                         const RelocationOptions& options, std::string* detail) {
  for (const auto& [name, p0] : start) {
    if (name == object) continue;
    const auto p = world.BodyPosition(world.BodyId(name));
    const double moved = std::hypot(p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]);
    if (moved > options.others_tolerance) {
      *detail = name + " moved " + std::to_string(static_cast<int>(moved * 1e3)) + " mm";
      return RelocationStatus::kDisturbedOthers;
    }
  }
  const int body = world.BodyId(object);
  const auto end = world.BodyPosition(body);
  if (peak_z - start.at(object)[2] < options.lift_min) {
    *detail = "the object was not lifted";
    return RelocationStatus::kGraspSlipped;
  }
  if (std::hypot(end[0] - destination[0], end[1] - destination[1]) > options.place_tolerance) {
    *detail = "the object ended off its place";
    return RelocationStatus::kMisplaced;
  }
  if (world.BodyTilt(body) * 180.0 / M_PI > options.max_tilt_deg) {
    *detail = "the object ended tilted";
    return RelocationStatus::kMisplaced;
  }
  return RelocationStatus::kFeasible;
}

std::vector<std::vector<std::string>> MinimalSets(std::vector<std::vector<std::string>> sets) {
  for (auto& s : sets) {
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
  }
  std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  std::vector<std::vector<std::string>> out;
  for (const auto& s : sets) {
    bool covered = false;
    for (const auto& kept : out) {
      covered = covered || std::includes(s.begin(), s.end(), kept.begin(), kept.end());
    }
    if (!covered) out.push_back(s);
  }
  return out;
}

namespace {

// What one physics run needs: the object, its checked paths and where it goes.
struct MovePlan {
  std::string object;
  const scene::ObjectSpec* spec = nullptr;
  double grasp_height = 0.0;                // above the table (m)
  double start_z = 0.0;                     // the object's centre height at the start (m)
  std::array<double, 2> destination = {0.0, 0.0};
  const control::CartesianPath* approach = nullptr;  // home to the grasp
  const control::CartesianPath* lift = nullptr;
  const control::CartesianPath* carry = nullptr;     // to the set-down
  const control::CartesianPath* retreat = nullptr;
  std::vector<const control::TrackResult*> checked;  // the STPIK check of every phase
};

// How a physics run ended, and the joint positions it went through.
struct PhysicsRun {
  RelocationStatus status = RelocationStatus::kFeasible;
  std::string detail;
  std::vector<sim::ArmVector> trajectory;
  bool ok() const { return status == RelocationStatus::kFeasible; }
};

// Moves the finger servos' targets from one opening to another over `seconds`, stepping.
void MoveFingers(sim::World& world, double from, double to, double seconds) {
  const int steps = static_cast<int>(seconds / world.model()->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    world.SetFingerTargets(from + (to - from) * (i + 1) / steps);
    world.Step(1);
  }
}

// Tracks a path in closed loop; on failure records the reason under `phase`. True when it held.
bool Follow(control::Stpik& loop, sim::World& world, const control::CartesianPath& path,
            const std::vector<std::string>& allowed, const char* phase, PhysicsRun* run) {
  const control::TrackResult r = control::Track(loop, world, path, allowed, false);
  run->trajectory.insert(run->trajectory.end(), r.q.begin(), r.q.end());
  if (r.ok()) return true;
  run->status = ReasonOf(r.status);
  run->detail = std::string(phase) + ": " + r.reason;
  return false;
}

// Back to `home` in joint space, the servos interpolating at `speed` (as checked); any contact
// of the arm with something else fails it.
void GoHome(sim::World& world, const sim::ArmVector& home, double speed, PhysicsRun* run) {
  const std::vector<double> q0 = world.ArmQ();
  double span = 0.0;
  for (int k = 0; k < sim::kArmDof; ++k) span = std::max(span, std::abs(home[k] - q0[k]));
  const int steps = std::max(1, static_cast<int>(span / speed / world.model()->opt.timestep));
  std::vector<double> target(sim::kArmDof);
  for (int i = 1; i <= steps + 250 && run->ok(); ++i) {
    const double u = std::min(1.0, static_cast<double>(i) / steps);
    for (int k = 0; k < sim::kArmDof; ++k) target[k] = q0[k] + u * (home[k] - q0[k]);
    world.SetArmTargets(target);
    world.Step(1);
    for (const sim::Contact& c : world.Contacts()) {
      if (sim::IsArmBody(c.body1) != sim::IsArmBody(c.body2)) {
        run->status = RelocationStatus::kCollision;
        run->detail = "homing: the arm touched " + (sim::IsArmBody(c.body1) ? c.body2 : c.body1);
      }
    }
  }
}

// The move itself: approach, close the fingers, hold (weld), lift, carry, release, retreat,
// home. `*top` tracks the object's highest point.
void RunMove(sim::World& world, control::Stpik& loop, const sim::ArmVector& home,
             const std::vector<sim::ObstacleShape>& all, const MovePlan& plan, const RelocationOptions& o,
             double* top, PhysicsRun* run) {
  const std::string& object = plan.object;
  world.SetFingerTargets(0.0);
  loop.SetObstacles(all, {object});
  if (!Follow(loop, world, *plan.approach, {object}, "approach", run)) return;
  // close the fingers gently, then let the hand hold what they hold
  MoveFingers(world, 0.0, o.finger_close, o.close_time);
  world.Step(100);
  const std::set<std::string> fingers = FingersOn(world, object);
  if (fingers.size() < 2) {
    run->status = RelocationStatus::kGraspFailed;
    run->detail = std::to_string(fingers.size()) + " finger(s) touch the object";
    return;
  }
  world.SetWeld(object, true);
  loop.SetObstacles(all, {object});
  const bool lifted = Follow(loop, world, *plan.lift, {object}, "carry", run);
  *top = std::max(*top, world.BodyPosition(world.BodyId(object))[2]);
  if (!lifted || !Follow(loop, world, *plan.carry, {object}, "carry", run)) return;
  if (FingersOn(world, object).size() < 2) {
    run->status = RelocationStatus::kGraspSlipped;
    run->detail = "the fingers lost the object during the carry";
    return;
  }
  world.SetWeld(object, false);
  MoveFingers(world, o.finger_close, 0.0, o.close_time);
  // the retreat starts with the open fingers around the object: it is left out of the
  // clearance tasks, and any contact with it still fails the move
  loop.SetObstacles(Without(sim::ArmKinematics::Obstacles(world), o.unperceived), {object});
  if (Follow(loop, world, *plan.retreat, {}, "retreat", run)) GoHome(world, home, o.homing_speed, run);
  world.Step(100);
}

// Executes a checked move in MuJoCo with the same controller (its path tolerances looser in
// closed loop: servo lag under load), in a world of only the objects it can touch (the others
// fixed where they stand), and judges it by what the physics did. On success the state goes
// back to `world`; on failure `world` is as it was.
PhysicsRun ExecuteInPhysics(const scene::SceneSpec& scene, const RelocationOptions& o, sim::World& world,
                            sim::ArmKinematics& kin, const std::vector<sim::ObstacleShape>& all,
                            const MovePlan& plan) {
  control::StpikOptions loop_options = o.stpik;
  loop_options.path_position_tolerance = std::max(loop_options.path_position_tolerance, 0.03);
  loop_options.path_orientation_tolerance = std::max(loop_options.path_orientation_tolerance, 10.0);
  loop_options.position_tolerance = std::max(loop_options.position_tolerance, 0.004);
  loop_options.orientation_tolerance = std::max(loop_options.orientation_tolerance, 2.0);
  const scene::ObjectSpec& spec = *plan.spec;
  std::vector<std::string> far;
  if (o.freeze_margin > 0.0) {
    far = OutOfReach(world, kin, plan.object, spec.FootprintRadius(), plan.grasp_height,
                     spec.height - plan.grasp_height, plan.checked, o.freeze_margin);
  }
  std::unique_ptr<sim::World> reduced;
  std::unique_ptr<sim::ArmKinematics> reduced_kin;
  if (!far.empty()) {
    reduced = std::make_unique<sim::World>(WithFixed(scene, world, far));
    reduced->CopyStateFrom(world);
    if (world.step_observer()) {  // a render watches the scene's world
      reduced->set_step_observer([&world](const sim::World& p) {
        world.CopyStateFrom(p);
        world.step_observer()(world);
      });
    }
    reduced_kin = std::make_unique<sim::ArmKinematics>(*reduced);
  }
  sim::World& phys = reduced ? *reduced : world;
  sim::ArmKinematics& kin_phys = reduced ? *reduced_kin : kin;
  kin_phys.SyncPositions(phys);
  control::Stpik loop(&kin_phys, loop_options);
  const std::map<std::string, std::array<double, 3>> start_pos = ObjectPositions(phys, scene);
  PhysicsRun run;
  double top = plan.start_z;
  try {
    RunMove(phys, loop, kin_phys.home(), all, plan, o, &top, &run);
  } catch (const sim::SimError& e) {
    run.status = RelocationStatus::kUnstable;
    run.detail = e.what();
  }
  // contacts decide: nobody else moved, no unplanned contact, lifted, placed upright
  if (run.ok() || run.status == RelocationStatus::kCollision) {
    phys.Step(250);  // let whatever was touched come to rest
    std::string detail;
    const RelocationStatus verdict = JudgeOutcome(phys, plan.object, start_pos, top, plan.destination, o, &detail);
    if (verdict == RelocationStatus::kDisturbedOthers || (run.ok() && verdict != RelocationStatus::kFeasible)) {
      run.status = verdict;
      run.detail = detail + (run.detail.empty() ? "" : " (" + run.detail + ")");
    }
  }
  if (run.ok() && reduced) world.CopyStateFrom(phys);
  if (!run.ok()) run.trajectory.clear();
  return run;
}

}  // namespace

const char* StatusName(RelocationStatus status) {
  switch (status) {
    case RelocationStatus::kFeasible: return "";
    case RelocationStatus::kOccluded: return "occluded";
    case RelocationStatus::kNoGrasp: return "no_grasp";
    case RelocationStatus::kNoPath: return "no_path";
    case RelocationStatus::kNoIk: return "no_ik";
    case RelocationStatus::kJointLimit: return "joint_limit";
    case RelocationStatus::kSelfCollision: return "self_collision";
    case RelocationStatus::kCollision: return "collision";
    case RelocationStatus::kGraspFailed: return "grasp_failed";
    case RelocationStatus::kGraspSlipped: return "grasp_slipped";
    case RelocationStatus::kDisturbedOthers: return "disturbed_others";
    case RelocationStatus::kMisplaced: return "misplaced";
    case RelocationStatus::kUnstable: return "unstable";
    case RelocationStatus::kNoPlace: return "no_place";
    case RelocationStatus::kUnknownObject: return "unknown_object";
  }
  return "?";
}

const char* StageName(Stage stage) {
  switch (stage) {
    case Stage::kNone: return "none";
    case Stage::kPlanning: return "planning";
    case Stage::kCheck: return "stpik_check";
    case Stage::kPhysics: return "physics";
  }
  return "?";
}

Relocator::Relocator(const scene::SceneSpec& scene, RelocationOptions options)
    : scene_(scene), options_(std::move(options)) {
  options_.stpik.Validate();
}

Relocation Relocator::Relocate(sim::World& world, const std::string& object,
                               const std::vector<std::array<double, 2>>& destinations,
                               const std::set<std::string>& settled) const {
  const auto start_time = Clock::now();
  Relocation out;
  if (destinations.empty()) {
    out.status = RelocationStatus::kNoPlace;
    out.reason = StatusName(out.status);
    out.refused_at = Stage::kPlanning;
    out.detail = "no free place to put the object";
    return out;
  }
  const scene::ObjectSpec* spec = scene_.Find(object);
  const int body = world.BodyId(object);
  if (spec == nullptr || body < 0) {
    out.status = RelocationStatus::kUnknownObject;
    out.reason = StatusName(out.status);
    out.refused_at = Stage::kPlanning;
    out.detail = "no object named '" + object + "'";
    return out;
  }
  // the state to go back to after a failed physics attempt (saved before the first one: a full
  // mjData copy costs more than a refusal in planning)
  std::optional<sim::Snapshot> before;
  const auto xyz = world.BodyPosition(body);
  const std::array<double, 2> here = {xyz[0], xyz[1]};
  const double table = scene_.table.height;

  // the world as obstacles, and the planner's bounds over the table
  const std::vector<sim::ObstacleShape> all = Without(sim::ArmKinematics::Obstacles(world), options_.unperceived);
  PlannerOptions po = options_.planner;
  po.table_height = table;
  po.lo = Eigen::Vector3d(scene_.table.center[0] - 0.5 * scene_.table.size[0],
                          scene_.table.center[1] - 0.5 * scene_.table.size[1], table + 0.03);
  po.hi = Eigen::Vector3d(scene_.table.center[0] + 0.5 * scene_.table.size[0],
                          scene_.table.center[1] + 0.5 * scene_.table.size[1], table + 0.6);
  const CartesianPlanner with_object(all, po);                   // X is an obstacle
  const CartesianPlanner without_object(Without(all, {object}), po);  // X is being handled
  std::vector<sim::ObstacleShape> table_only;
  for (const sim::ObstacleShape& o : all) {
    if (o.kind == sim::ObstacleShape::Kind::kPlane) table_only.push_back(o);
  }
  const CartesianPlanner movables_ignored(table_only, po);
  // one planner per other movable object, to name each that an approach corridor touches
  std::vector<CartesianPlanner> each_object;
  for (const sim::ObstacleShape& o : all) {
    if (o.name != object && o.kind != sim::ObstacleShape::Kind::kPlane) each_object.emplace_back(std::vector{o}, po);
  }

  const std::vector<GraspCandidate> candidates = SideGrasps(scene_, *spec, here, options_.grasp);
  const HandVolume hand = options_.hand;
  HandVolume carrying = hand;
  carrying.carrying = true;

  if (kin_ == nullptr || kin_world_ != world.id()) {
    kin_ = std::make_shared<sim::ArmKinematics>(world);
    kin_world_ = world.id();
  }
  sim::ArmKinematics& kin = *kin_;
  kin.SyncPositions(world);
  kin.SetQ(kin.home());
  const Eigen::Vector3d p_home = kin.ToolPosition();
  const Eigen::Matrix3d R_home = kin.ToolRotation();
  // along the path the check allows the lag that the published joint speeds cause in free space
  // (clearance and joint limits are tasks, not tolerances); the end of every path is strict
  control::StpikOptions check_options = options_.stpik;
  check_options.path_position_tolerance = std::max(check_options.path_position_tolerance, 0.03);
  check_options.path_orientation_tolerance = std::max(check_options.path_orientation_tolerance, 10.0);
  check_options.rate = options_.check_rate;
  control::Stpik stpik(&kin, check_options);
  // each phase starts and ends at rest: it is timed at the brisk speeds if the check passes
  // them, else at the careful ones (whose failure is the one reported)
  const std::array<std::array<double, 2>, 2> timings = {
      std::array<double, 2>{options_.linear_speed, options_.angular_speed},
      std::array<double, 2>{options_.careful_linear_speed, options_.careful_angular_speed}};
  auto check_timed = [&](const sim::ArmVector& q0, const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                         const std::vector<ToolState>& states) {
    TimedPath timed;
    for (const auto& [v, w] : timings) {
      timed.path = PathThrough(p0, R0, states, v, w);
      timed.check = control::Check(stpik, q0, timed.path);
      if (timed.check.ok()) break;
    }
    return timed;
  };

  std::vector<std::vector<std::string>> blockers;
  RelocationStatus last_reason = RelocationStatus::kOccluded;
  std::string last_detail;
  Stage last_stage = Stage::kPlanning;  // where the reported refusal happened
  int physics_tries = 0;
  out.timing["grasps"] = 0.0;
  for (const GraspCandidate& g : candidates) {
    auto t0 = Clock::now();
    // the approach corridor with the movable objects ignored: what would it touch?
    const ToolState pre{g.pre_grasp, g.yaw}, grasp{g.grasp, g.yaw}, lift{g.lift, g.yaw};
    if (!movables_ignored.SegmentValid(pre, grasp, hand) ||
        !movables_ignored.SegmentValid(grasp, lift, carrying)) {
      continue;  // the table itself is in the way: no relocation of others helps
    }
    std::set<std::string> in_way;
    const int n = 24;
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      const ToolState s{pre.p + u * (grasp.p - pre.p), g.yaw};
      for (const CartesianPlanner& single : each_object) {
        if (const std::optional<std::string> hit = single.Collides(s, hand)) in_way.insert(*hit);
      }
    }
    out.timing["grasps"] += Seconds(t0);
    if (!in_way.empty()) {
      blockers.emplace_back(in_way.begin(), in_way.end());
      continue;
    }

    // plan the tool's path to the grasp: home -> above the pre-grasp -> pre-grasp -> grasp
    t0 = Clock::now();
    carrying.object_radius = spec->FootprintRadius();
    carrying.object_below = g.grasp_height;
    carrying.object_above = spec->height - g.grasp_height;
    const double safe = table + std::max(options_.safe_height, spec->height + 0.12);
    const ToolState above_pre{Eigen::Vector3d(pre.p.x(), pre.p.y(), safe), g.yaw};
    const ToolState home_state{p_home, g.yaw};
    const PlanResult to_pre = with_object.Plan(home_state, above_pre, hand);
    const bool down_ok = with_object.SegmentValid(above_pre, pre, hand);
    out.timing["planning"] += Seconds(t0);
    if (to_pre.status != PlanStatus::kOk || !down_ok) {
      last_reason = RelocationStatus::kNoPath;
      last_stage = Stage::kPlanning;
      last_detail = std::string("no collision-free tool path to the pre-grasp (") +
                    PlanStatusName(to_pre.status) + ")";
      continue;
    }
    std::vector<ToolState> phase_a(to_pre.waypoints.begin() + 1, to_pre.waypoints.end());
    phase_a.push_back(pre);
    phase_a.push_back(grasp);

    // STPIK check of the whole arm before any physics (fail fast): approach and lift once,
    // then the carry and retreat to each destination
    auto refused_by_check = [&](const std::string& phase, const control::TrackResult& check) {
      last_reason = ReasonOf(check.status);
      last_stage = Stage::kCheck;
      char at[64];
      std::snprintf(at, sizeof at, " at %.1f s", check.time);
      last_detail = "STPIK check, " + phase + at + ": " + check.reason;
      // the objects that held the arm: moving them (all) opens this approach
      std::vector<std::string> hit = ObstaclesIn(check.reason, scene_);
      hit.erase(std::remove(hit.begin(), hit.end(), object), hit.end());
      if (!hit.empty()) blockers.push_back(hit);
    };
    t0 = Clock::now();
    stpik.SetObstacles(all, {object});
    const TimedPath path_a = check_timed(kin.home(), p_home, R_home, phase_a);
    const bool approach_ok = path_a.check.ok();
    TimedPath path_lift;
    if (approach_ok) {
      path_lift = check_timed(path_a.check.q.back(), grasp.p, SideGraspRotation(g.yaw), {lift});
    }
    const control::TrackResult& check = approach_ok ? path_lift.check : path_a.check;
    out.timing["stpik_check"] += Seconds(t0);
    if (!check.ok()) {
      refused_by_check(approach_ok ? "lift" : "approach", check);
      continue;
    }
    const sim::ArmVector q_lifted = check.q.back();

    for (const std::array<double, 2>& destination : destinations) {
      // the place: the same grasp height above the destination, approached along its bearing
      t0 = Clock::now();
      const double place_yaw =
          std::atan2(destination[1] - scene_.robot_xy[1], destination[0] - scene_.robot_xy[0]);
      const Eigen::Vector3d place_p(destination[0], destination[1], table + g.grasp_height + 0.004);
      const ToolState place{place_p, place_yaw};
      const ToolState above_place{Eigen::Vector3d(place_p.x(), place_p.y(), safe), place_yaw};
      const Eigen::Vector3d back_dir(std::cos(place_yaw), std::sin(place_yaw), 0.0);
      const ToolState retreat{place_p - options_.grasp.standoff * back_dir, place_yaw};
      const ToolState above_retreat{Eigen::Vector3d(retreat.p.x(), retreat.p.y(), safe), place_yaw};
      const PlanResult carry = without_object.Plan(ToolState{lift.p, g.yaw}, above_place, carrying);
      const bool set_down_ok = without_object.SegmentValid(above_place, place, carrying);
      out.timing["planning"] += Seconds(t0);
      if (carry.status != PlanStatus::kOk || !set_down_ok) {
        last_reason = RelocationStatus::kNoPath;
        last_stage = Stage::kPlanning;
      last_stage = Stage::kPlanning;
        last_detail = std::string("no collision-free carry (") + PlanStatusName(carry.status) + ")";
        if (!carry.blocking.empty()) blockers.push_back({carry.blocking});
        continue;
      }
      std::vector<ToolState> phase_b(carry.waypoints.begin() + 1, carry.waypoints.end());
      phase_b.push_back(place);
      const std::vector<ToolState> phase_c = {retreat, above_retreat};
      t0 = Clock::now();
      const TimedPath path_b = check_timed(q_lifted, lift.p, SideGraspRotation(g.yaw), phase_b);
      const bool carry_ok = path_b.check.ok();
      // the retreat starts with the open fingers around the set-down object: it stays out of
      // the clearance tasks (as in the physics run, where any contact with it still fails)
      TimedPath path_c;
      if (carry_ok) {
        path_c = check_timed(path_b.check.q.back(), place.p, SideGraspRotation(place_yaw), phase_c);
      }
      const bool retreat_ok = carry_ok && path_c.check.ok();
      // then home in joint space, at the homing speed, clear of the object where it now stands
      control::TrackResult homing;
      if (retreat_ok) {
        std::vector<sim::ObstacleShape> placed = all;
        const Eigen::Vector3d shift(destination[0] - here[0], destination[1] - here[1], 0.0);
        for (sim::ObstacleShape& o : placed) {
          if (o.name != object) continue;
          o.a_W += shift;
          o.b_W += shift;
        }
        stpik.SetObstacles(placed);
        homing = control::CheckJointLine(stpik, path_c.check.q.back(), kin.home(), options_.homing_speed);
        stpik.SetObstacles(all, {object});
      }
      const control::TrackResult& tail = retreat_ok ? homing : carry_ok ? path_c.check : path_b.check;
      out.timing["stpik_check"] += Seconds(t0);
      if (!tail.ok()) {
        refused_by_check(retreat_ok ? "homing" : carry_ok ? "retreat" : "carry", tail);
        continue;
      }
      out.approach_yaw = g.yaw;
      out.destination = destination;
      if (!options_.physics) {
        // planning only: the object is set down at its place without simulating the move
        world.PlaceBody(object, {destination[0], destination[1], table + 0.5 * spec->height});
        out.feasible = true;
        out.status = RelocationStatus::kFeasible;
        out.reason.clear();
        out.detail = "planned and checked (no physics)";
        out.timing["total"] = Seconds(start_time);
        return out;
      }
      if (physics_tries++ >= options_.physics_attempts) break;

      // execution in MuJoCo with the same controller; contacts decide
      t0 = Clock::now();
      if (!before) before = world.Save();
      MovePlan plan;
      plan.object = object;
      plan.spec = spec;
      plan.grasp_height = g.grasp_height;
      plan.start_z = xyz[2];
      plan.destination = destination;
      plan.approach = &path_a.path;
      plan.lift = &path_lift.path;
      plan.carry = &path_b.path;
      plan.retreat = &path_c.path;
      plan.checked = {&path_a.check, &path_lift.check, &path_b.check, &path_c.check, &homing};
      PhysicsRun run = ExecuteInPhysics(scene_, options_, world, kin, all, plan);
      out.timing["physics"] += Seconds(t0);
      if (run.status == RelocationStatus::kFeasible) {
        out.trajectory = std::move(run.trajectory);
        out.feasible = true;
        out.status = RelocationStatus::kFeasible;
        out.reason.clear();
        out.detail = "relocated";
        out.timing["total"] = Seconds(start_time);
        return out;
      }
      const RelocationStatus failure = run.status;
      const std::string failure_detail = run.detail;
      last_reason = failure;
      last_stage = Stage::kPhysics;
      last_detail = failure_detail;
      world.SetWeld(object, false);
      world.Restore(*before);
    }
    if (physics_tries > options_.physics_attempts) break;
  }
  out.feasible = false;
  // a set naming an object that is not to be moved again cannot clear its approach
  blockers.erase(std::remove_if(blockers.begin(), blockers.end(),
                                [&](const std::vector<std::string>& set) {
                                  return std::any_of(set.begin(), set.end(), [&](const std::string& n) {
                                    return settled.count(n) != 0;
                                  });
                                }),
                 blockers.end());
  out.blockers = MinimalSets(blockers);
  out.status = last_reason;
  out.refused_at = last_stage;
  out.detail = last_detail.empty() ? (blockers.empty() ? "no side grasp can reach the object"
                                                       : "every approach is blocked")
                                   : last_detail;
  if (blockers.empty() && last_reason == RelocationStatus::kOccluded) out.status = RelocationStatus::kNoGrasp;
  // objects in the way of some approaches, and the others impossible whatever is moved:
  // occluded (the detail says why the clear approaches failed)
  if (!out.blockers.empty()) out.status = RelocationStatus::kOccluded;
  out.reason = StatusName(out.status);
  out.timing["total"] = Seconds(start_time);
  return out;
}

}  // namespace qtree::motion
