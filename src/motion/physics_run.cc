// Executing a checked move in MuJoCo.
#include "motion/physics_run.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/format.h"
#include "control/geometry.h"
#include "control/tracker.h"
#include "motion/relocator.h"
#include "motion/run_watch.h"
#include "sim/settle.h"

namespace qtree::motion {

namespace {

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
  for (scene::ObjectSpec* o : out.MutableObjects()) {
    if (std::find(names.begin(), names.end(), o->name) == names.end()) continue;
    const int b = world.BodyId(o->name);
    const std::array<double, 3> p = world.BodyPosition(b);
    const std::array<double, 4> q = world.BodyQuat(b);
    o->fixed = true;
    o->fixed_pose = {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
  }
  return out;
}


// After the fingers closed: steps until the object stops moving in the hand (the fingers
// centre it between them on the table), 0.2 s at least and 2 s at most.
void SettleGrip(sim::World& world, const std::string& object) {
  const int hand = world.BodyId(kHandBody), body = world.BodyId(object);
  const double dt = world.model()->opt.timestep;
  auto offset = [&] {
    const std::array<double, 3> h = world.BodyPosition(hand), b = world.BodyPosition(body);
    return Eigen::Vector3d(b[0] - h[0], b[1] - h[1], b[2] - h[2]);
  };
  const int window = static_cast<int>(0.1 / dt);
  Eigen::Vector3d last = offset();
  for (int i = 1; i <= static_cast<int>(2.0 / dt); ++i) {
    world.Step(1);
    if (i % window != 0) continue;
    const Eigen::Vector3d now = offset();
    if (i * dt >= 0.2 - 1e-9 && (now - last).norm() < 0.0002) return;  // under 2 mm/s
    last = now;
  }
}

// Tracks a path in closed loop; on failure records the reason under `phase`. True when it held.
bool Follow(control::Stpik& loop, sim::World& world, const control::CartesianPath& path,
            const std::vector<std::string>& allowed, const char* phase, PhysicsRun* run) {
  const control::TrackResult r = control::Track(loop, world, path, allowed, false);
  run->trajectory.insert(run->trajectory.end(), r.q.begin(), r.q.end());
  // the path's margins: the largest error along it, the arm's closest approach to an obstacle
  Margins& m = run->margins;
  m.path_error.Set(std::max(m.path_error.measured ? m.path_error.value : 0.0, r.max_position_error),
                   loop.options().path_position_tolerance);
  m.arm_clearance.Set(std::min(m.arm_clearance.measured ? m.arm_clearance.value : 1e9, r.min_obstacle_distance),
                      loop.options().obstacle_minimum, true);
  if (r.ok()) return true;
  run->status = StatusOf(r.status);
  run->detail = std::string(phase) + ": " + r.reason;
  return false;
}

// To `home` (or any configuration) in joint space, the servos interpolating at `speed` (as
// checked); any contact of the arm with something else fails it.
void GoHome(sim::World& world, const sim::ArmVector& home, double speed, PhysicsRun* run, const char* what = "homing") {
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
        run->detail = std::string(what) + ": the arm touched " + (sim::IsArmBody(c.body1) ? c.body2 : c.body1);
      }
    }
  }
}

// Fingers held from the grip to the release, released on every way out of the move.
class FingerHold {
 public:
  explicit FingerHold(sim::World& world) : world_(world) {}
  ~FingerHold() { Release(); }
  void Hold(int k, double stiffness) {
    if (held_.insert(k).second) world_.HoldFinger(k, stiffness);
  }
  bool held(int k) const { return held_.count(k) > 0; }
  void Release() {
    if (!held_.empty()) world_.ReleaseFingers();
    held_.clear();
  }

 private:
  sim::World& world_;
  std::set<int> held_;
};

// MuJoCo's no-slip pass only while the hand holds the object, from the closing of the fingers
// to their opening: that is where friction must not creep (a grip). In the approach, the
// retreat and the joint-space moves the arm may at most brush the object, and the pass costs
// about a fifth of a physics call there. On again when the move ends, however it ends.
class NoSlipWhileHolding {
 public:
  explicit NoSlipWhileHolding(sim::World& world) : world_(world) { world_.SetNoSlip(false); }
  ~NoSlipWhileHolding() { world_.SetNoSlip(true); }
  NoSlipWhileHolding(const NoSlipWhileHolding&) = delete;
  NoSlipWhileHolding& operator=(const NoSlipWhileHolding&) = delete;
  void Hold() { world_.SetNoSlip(true); }
  void Release() { world_.SetNoSlip(false); }

 private:
  sim::World& world_;
};

// Closes the fingers in `seconds`; with `hold`, holds them (`stiffness`). Finger 1, the single
// finger facing the pair 2 and 3, is then held as soon as its proximal phalanx touches the
// object: the pair, together twice its force, would push it back to its open stop with the
// object against it (off the tool centre, and still touching the open hand at the retreat).
void CloseFingers(sim::World& world, const std::string& object, double to, double seconds, double stiffness,
                  FingerHold* hold) {
  const int steps = static_cast<int>(seconds / world.model()->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    if (hold != nullptr && !hold->held(0) && FingersOn(world, object).count("finger_1") > 0) hold->Hold(0, stiffness);
    for (int k = 0; k < 3; ++k) {
      if (hold == nullptr || !hold->held(k)) world.SetFingerTarget(k, to * (i + 1) / steps);
    }
    world.Step(1);
  }
  if (hold == nullptr) return;
  for (int k = 0; k < 3; ++k) hold->Hold(k, stiffness);
}

// Opens the fingers from where they are to fully open in `seconds` (a ramp from the closing
// target would first squeeze the object, and push it out of the hand along the approach).
void OpenFingers(sim::World& world, double seconds) {
  const std::vector<double> from = world.FingerQ();
  const int steps = static_cast<int>(seconds / world.model()->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    for (int k = 0; k < static_cast<int>(from.size()); ++k) {
      world.SetFingerTarget(k, from[k] * (1.0 - static_cast<double>(i + 1) / steps));
    }
    world.Step(1);
  }
}

// A path moved by `shift`: every waypoint by all of it, or (`ramp`) by the share of the path's
// time that has passed at it, so that the path starts where it did.
control::CartesianPath Shifted(const control::CartesianPath& path, const Eigen::Vector3d& shift, bool ramp) {
  std::vector<control::Waypoint> wps = path.waypoints();
  const double T = path.duration();
  for (control::Waypoint& w : wps) w.p += (ramp && T > 0.0 ? w.t / T : 1.0) * shift;
  return control::CartesianPath(std::move(wps));
}

// Where the set-down must move so that the object, where the fingers left it off the tool
// centre at the grasp (in the tool's frame), lands on the planned place: the horizontal part of
// that offset turned to the set-down's heading, reversed; none past `limit` (such a grip is
// judged as it falls).
Eigen::Vector3d SetDownShift(const sim::World& world, const MovePlan& plan, double limit) {
  const control::Waypoint& grasp = plan.approach->phases[0].path.waypoints().back();
  const control::Waypoint& set_down = plan.transfer->phases[0].path.waypoints().back();
  const std::array<double, 3> p = world.BodyPosition(world.BodyId(plan.object));
  const Eigen::Vector3d off(p[0] - grasp.p.x(), p[1] - grasp.p.y(), 0.0);
  Eigen::Vector3d shift = -(set_down.q * (grasp.q.conjugate() * off));
  shift.z() = 0.0;
  return shift.norm() <= limit ? shift : Eigen::Vector3d::Zero();
}

// The carry shifted by `*shift`, or by half of it, the first that the STPIK check passes from
// where the arm is now; else the carry as planned (and *shift zero): a set-down moved toward
// another object may bring the hand too close to it for the controller to hold the path.
control::CartesianPath CheckedShift(control::Stpik& loop, const sim::World& world, const control::CartesianPath& carry,
                                    Eigen::Vector3d* shift) {
  if (shift->squaredNorm() == 0.0) return carry;
  const std::vector<double> now = world.ArmQ();
  const sim::ArmVector q0 = Eigen::Map<const sim::ArmVector>(now.data());
  for (const double part : {1.0, 0.5}) {
    control::CartesianPath shifted = Shifted(carry, part * *shift, true);
    if (control::Check(loop, q0, shifted).ok()) {
      *shift *= part;
      return shifted;
    }
  }
  shift->setZero();
  return carry;
}

// The move itself: approach, close the fingers, hold (weld), lift, carry, release, retreat,
// home. `*top` tracks the object's highest point.
void RunMove(sim::World& world, control::Stpik& loop, const sim::ArmVector& home,
             const std::vector<sim::ObstacleShape>& all, const MovePlan& plan, const RelocationOptions& o,
             double* top, Phase* phase, GripMonitor* grip, PhysicsRun* run) {
  const std::string& object = plan.object;
  NoSlipWhileHolding noslip(world);
  *phase = Phase::kApproach;
  world.SetFingerTargets(0.0);
  loop.SetObstacles(all, {object});
  if (!plan.approach->transit.q.empty()) {
    GoHome(world, plan.approach->transit.q.back(), o.homing_speed, run, "turn");
    if (!run->ok()) return;
  }
  if (!Follow(loop, world, plan.approach->phases[0].path, {object}, "approach", run)) return;
  // close the fingers gently, then let the hand hold what they hold
  *phase = Phase::kGrasp;
  noslip.Hold();
  FingerHold hold(world);
  const bool weld = world.HasWeld(object);
  CloseFingers(world, object, o.finger_close, o.close_time, o.finger_hold,
               !weld && o.finger_hold > 0.0 ? &hold : nullptr);
  if (weld) {
    world.Step(100);
  } else {
    SettleGrip(world, object);
  }
  const std::set<std::string> fingers = FingersOn(world, object);
  if (fingers.size() < 2) {
    run->status = RelocationStatus::kGraspFailed;
    run->detail = std::to_string(fingers.size()) + " finger(s) touch the object";
    return;
  }
  grip->Start(world, world.SetWeld(object, true));
  loop.SetObstacles(all, {object});
  *phase = Phase::kLift;
  const bool lifted = Follow(loop, world, plan.approach->phases[1].path, {object}, "carry", run);
  *top = std::max(*top, world.BodyPosition(world.BodyId(object))[2]);
  *phase = Phase::kCarry;
  Eigen::Vector3d shift =
      o.place_by_grip && !world.HasWeld(object) ? SetDownShift(world, plan, 2.0 * o.place_tolerance) : Eigen::Vector3d::Zero();
  if (!lifted) return;
  run->grip.set_down_wanted = shift.norm();
  const control::CartesianPath carry = CheckedShift(loop, world, plan.transfer->phases[0].path, &shift);
  run->grip.set_down_shift = shift.norm();
  if (!Follow(loop, world, carry, {object}, "carry", run)) return;
  if (FingersOn(world, object).size() < 2) {
    run->status = RelocationStatus::kGraspSlipped;
    run->detail = "the fingers lost the object during the carry";
    return;
  }
  *phase = Phase::kPlace;
  grip->Stop();
  world.SetWeld(object, false);
  hold.Release();
  OpenFingers(world, o.close_time);
  noslip.Release();
  // the retreat starts with the open fingers around the object: it is left out of the
  // clearance tasks, and a finger may brush it on the way out; where it then stands is judged
  // after the move (on its place, upright), and a contact with anything else fails the move
  loop.SetObstacles(Without(sim::ArmKinematics::Obstacles(world), o.unperceived), {object});
  *phase = Phase::kRetreat;
  if (Follow(loop, world, Shifted(plan.transfer->phases[1].path, shift, false), {object}, "retreat", run)) {
    *phase = Phase::kHome;
    GoHome(world, home, o.homing_speed, run);
  }
  world.Step(100);
}

}  // namespace

// The obstacles without the named ones.
std::vector<sim::ObstacleShape> Without(const std::vector<sim::ObstacleShape>& all,
                                        const std::set<std::string>& names) {
  std::vector<sim::ObstacleShape> out;
  for (const sim::ObstacleShape& o : all) {
    if (names.count(o.name) == 0) out.push_back(o);
  }
  return out;
}

control::StpikOptions AlongPathsLoosened(control::StpikOptions options) {
  options.path_position_tolerance = std::max(options.path_position_tolerance, 0.03);
  options.path_orientation_tolerance = std::max(options.path_orientation_tolerance, 10.0);
  return options;
}

namespace {

// The world a move runs in: `world` itself, or a copy with the objects out of the arm's reach
// fixed (fewer bodies to step) or one of its own (`own`, another fidelity's physics).
class RunWorld {
 public:
  RunWorld(const scene::SceneSpec& scene, const RelocationOptions& o, sim::World& world, sim::ArmKinematics& kin,
           const MovePlan& plan, bool own) {
    const scene::ObjectSpec& spec = *plan.spec;
    std::vector<const control::TrackResult*> checked = {&plan.transfer->homing, &plan.approach->transit};
    for (const CheckedMove* part : {plan.approach, plan.transfer}) {
      for (const CheckedPhase& phase : part->phases) checked.push_back(&phase.check);
    }
    std::vector<std::string> far;
    if (o.freeze_margin > 0.0) {
      far = OutOfReach(world, kin, plan.object, spec.FootprintRadius(), plan.grasp_height,
                       spec.height - plan.grasp_height, checked, o.freeze_margin);
    }
    if (!far.empty() || own) {
      reduced_ = std::make_unique<sim::World>(WithFixed(scene, world, far));
      reduced_->CopyStateFrom(world);
      reduced_kin_ = std::make_unique<sim::ArmKinematics>(*reduced_);
    }
    world_ = reduced_ ? reduced_.get() : &world;
    kin_ = reduced_ ? reduced_kin_.get() : &kin;
    kin_->SyncPositions(*world_);
  }
  sim::World& world() { return *world_; }
  sim::ArmKinematics& kin() { return *kin_; }
  bool copy() const { return reduced_ != nullptr; }

 private:
  std::unique_ptr<sim::World> reduced_;
  std::unique_ptr<sim::ArmKinematics> reduced_kin_;
  sim::World* world_;
  sim::ArmKinematics* kin_;
};

// Held by friction: no more than a little slip and turn in the hand from closing to opening
// (a weld's figures are reported, not judged).
void JudgeGrip(const RelocationOptions& o, PhysicsRun* run) {
  if (run->grip.measured && !run->grip.weld) {
    run->margins.slip.Set(run->grip.slip, o.max_slip);
    run->margins.hand_turn.Set(run->grip.tilt_deg, o.max_hand_tilt_deg);
  }
  if (!run->ok() || run->grip.weld) return;
  if (run->grip.slip > o.max_slip) {
    run->status = RelocationStatus::kGraspSlipped;
    run->detail = Format("the object slipped %.1f mm in the hand (at most %.1f)", 1e3 * run->grip.slip, 1e3 * o.max_slip);
  } else if (run->grip.tilt_deg > o.max_hand_tilt_deg) {
    run->status = RelocationStatus::kGraspSlipped;
    run->detail = Format("the object turned %.1f deg in the hand (at most %.1f)", run->grip.tilt_deg, o.max_hand_tilt_deg);
  }
}

// Contacts decide: nobody else moved, no unplanned contact, lifted, placed upright.
void JudgeEnd(sim::World& phys, const MovePlan& plan, const std::map<std::string, std::array<double, 3>>& start_pos,
              double top, const RelocationOptions& o, PhysicsRun* run) {
  if (run->ok() || run->status == RelocationStatus::kCollision) {
    phys.Step(250);  // let whatever was touched come to rest
    std::string detail;
    const RelocationStatus verdict =
        JudgeOutcome(phys, plan.object, start_pos, top, plan.destination, o, &detail, &run->margins);
    if (verdict == RelocationStatus::kDisturbedOthers || (run->ok() && verdict != RelocationStatus::kFeasible)) {
      run->status = verdict;
      run->detail = detail + (run->detail.empty() ? "" : " (" + run->detail + ")");
    }
  }
  run->grip.placed_tilt_deg = phys.BodyTilt(phys.BodyId(plan.object)) * 180.0 / M_PI;
}

}  // namespace

PhysicsRun ExecuteInPhysics(const scene::SceneSpec& scene, const RelocationOptions& o, sim::World& world,
                            sim::ArmKinematics& kin, const std::vector<sim::ObstacleShape>& all,
                            const MovePlan& plan, bool own_world) {
  control::StpikOptions loop_options = AlongPathsLoosened(o.stpik);
  loop_options.position_tolerance = std::max(loop_options.position_tolerance, 0.004);
  loop_options.orientation_tolerance = std::max(loop_options.orientation_tolerance, 2.0);
  RunWorld where(scene, o, world, kin, plan, own_world);
  sim::World& phys = where.world();
  control::Stpik loop(&where.kin(), loop_options);
  const std::map<std::string, std::array<double, 3>> start_pos = ObjectPositions(phys, scene);
  PhysicsRun run;
  const double t_start = phys.data()->time;
  double top = plan.start_z;
  Recorder recorder(o.record_fps, world, phys);
  GripMonitor grip(phys, plan.object);
  SolverWatch solver;
  // the caller's own observer of `world` keeps seeing every step, in whichever world it runs
  const std::function<void(const sim::World&)> outer = world.step_observer();
  phys.set_step_observer([&recorder, &grip, &solver, &outer](const sim::World& p) {
    grip.OnStep(p);
    solver.OnStep(p);
    if (recorder.on()) recorder.OnStep(p);
    if (outer) outer(p);
  });
  try {
    RunMove(phys, loop, where.kin().home(), all, plan, o, &top, &recorder.phase, &grip, &run);
  } catch (const sim::SimError& e) {
    run.status = RelocationStatus::kUnstable;
    run.detail = e.what();
  }
  const GripFigures set_down = run.grip;  // what RunMove wrote of the set-down
  run.grip = grip.figures();
  run.grip.set_down_wanted = set_down.set_down_wanted;
  run.grip.set_down_shift = set_down.set_down_shift;
  JudgeGrip(o, &run);
  JudgeEnd(phys, plan, start_pos, top, o, &run);
  solver.Into(&run.margins);
  run.margins.held = run.ok();
  phys.set_step_observer(where.copy() ? nullptr : outer);
  run.simulated = phys.data()->time - t_start;
  if (run.ok() && recorder.on()) run.record = recorder.Finish(phys);
  if (run.ok() && where.copy()) world.CopyStateFrom(phys);
  if (!run.ok()) run.trajectory.clear();
  return run;
}

}  // namespace qtree::motion
