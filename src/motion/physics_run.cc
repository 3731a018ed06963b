// Executing a checked move in MuJoCo: the move's script (approach, grasp, lift, carry, place,
// retreat, home) and the run that watches it; the hand's control is in hand.cc, the world of
// the move in run_world.cc, the verdict in physics_verdict.cc.
#include "motion/physics_run.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/format.h"
#include "control/geometry.h"
#include "control/tracker.h"
#include "motion/hand.h"
#include "motion/physics_verdict.h"
#include "motion/relocator.h"
#include "motion/run_watch.h"
#include "motion/run_world.h"
#include "sim/settle.h"

namespace qtree::motion {

namespace {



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
  for (size_t k = 0; k < q0.size(); ++k) span = std::max(span, std::abs(home[k] - q0[k]));
  const int steps = std::max(1, static_cast<int>(span / speed / world.model()->opt.timestep));
  std::vector<double> target(q0.size());
  for (int i = 1; i <= steps + 250 && run->ok(); ++i) {
    const double u = std::min(1.0, static_cast<double>(i) / steps);
    for (size_t k = 0; k < q0.size(); ++k) target[k] = q0[k] + u * (home[k] - q0[k]);
    world.SetArmTargets(target);
    world.Step(1);
    for (const sim::Contact& c : world.Contacts()) {
      const scene::ArmDescription& arm = world.arm();
      if (arm.IsArmBody(c.body1) != arm.IsArmBody(c.body2)) {
        run->status = RelocationStatus::kCollision;
        run->detail = std::string(what) + ": the arm touched " + (arm.IsArmBody(c.body1) ? c.body2 : c.body1);
      }
    }
  }
}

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
  const sim::ArmVector q0 = sim::ToArmVector(now);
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
  Hand hand(world);
  const bool weld = world.HasWeld(object);
  const scene::ArmDescription& arm = world.arm();
  hand.Close(object, arm.finger_close, o.close_time, !weld && o.hold_fingers ? arm.finger_hold_stiffness : 0.0);
  if (weld) {
    world.Step(100);
  } else {
    hand.Settle(object);
  }
  const std::set<std::string> fingers = hand.On(object);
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
  if (hand.On(object).size() < 2) {
    run->status = RelocationStatus::kGraspSlipped;
    run->detail = "the fingers lost the object during the carry";
    return;
  }
  *phase = Phase::kPlace;
  grip->Stop();
  world.SetWeld(object, false);
  hand.Open(o.close_time);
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

PhysicsRun ExecuteAdjudicated(const scene::SceneSpec& scene, const RelocationOptions& o, sim::World& world,
                              sim::ArmKinematics& kin, const std::vector<sim::ObstacleShape>& all,
                              const MovePlan& plan, const sim::Snapshot& before) {
  PhysicsRun run = ExecuteInPhysics(scene, o, world, kin, all, plan);
  if (!(o.adjudicate_band > 0.0 && run.margins.WithinBand(o.adjudicate_band))) return run;
  // the move again from where it started, at the reference fidelity
  world.SetWeld(plan.object, false);
  world.Restore(before);
  scene::SceneSpec reference = scene;
  reference.physics = scene.physics.AtReference(o.reference_timestep);
  const std::string first = run.ok() ? "held" : StatusName(run.status);
  const double simulated = run.simulated;
  run = ExecuteInPhysics(reference, o, world, kin, all, plan, true);
  run.simulated += simulated;
  run.margins.adjudicated = true;
  if (!run.ok()) {
    run.detail += Format(" (judged again at a %g ms step: %s at the scene's)", 1e3 * o.reference_timestep, first.c_str());
  }
  return run;
}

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
