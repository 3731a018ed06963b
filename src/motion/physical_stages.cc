// The stages of a relocation in a simulated world.
#include "motion/physical_stages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "common/format.h"
#include "motion/physics_run.h"

namespace qtree::motion {

namespace {

// The planner's options with its bounds over the table.
PlannerOptions OverTheTable(const scene::SceneSpec& scene, PlannerOptions po) {
  const double table = scene.table.height;
  po.table_height = table;
  po.lo = Eigen::Vector3d(scene.table.center[0] - 0.5 * scene.table.size[0],
                          scene.table.center[1] - 0.5 * scene.table.size[1], table + 0.03);
  po.hi = Eigen::Vector3d(scene.table.center[0] + 0.5 * scene.table.size[0],
                          scene.table.center[1] + 0.5 * scene.table.size[1], table + 0.6);
  return po;
}

std::vector<sim::ObstacleShape> Planes(const std::vector<sim::ObstacleShape>& all) {
  std::vector<sim::ObstacleShape> out;
  for (const sim::ObstacleShape& o : all) {
    if (o.kind == sim::ObstacleShape::Kind::kPlane) out.push_back(o);
  }
  return out;
}

// The check's controller options: path tolerances as in closed loop, at the check's rate.
control::StpikOptions CheckOptions(const RelocationOptions& o) {
  control::StpikOptions c = AlongPathsLoosened(o.stpik);
  c.rate = o.check_rate;
  return c;
}

// Samples along the pre-grasp to grasp segment where the corridor is screened.
constexpr int kCorridorSamples = 24;

}  // namespace

PhysicalStages::PhysicalStages(const scene::SceneSpec& scene, const RelocationOptions& options, sim::World& world,
                               sim::ArmKinematics& kin, const scene::ObjectSpec& object, control::CheckMemo* memo)
    : scene_(scene),
      options_(options),
      hand_(PlannerHand(world)),
      world_(world),
      kin_(kin),
      object_(object),
      start_(world.BodyPosition(world.BodyId(object.name))),
      all_(Without(sim::ArmKinematics::Obstacles(world), options.unperceived)),
      with_object_(all_, OverTheTable(scene, options.planner)),
      without_object_(Without(all_, {object.name}), OverTheTable(scene, options.planner)),
      table_only_(Planes(all_), OverTheTable(scene, options.planner)),
      stpik_(&kin, CheckOptions(options)),
      memo_(memo) {
  for (const sim::ObstacleShape& o : all_) {
    if (o.name != object.name && o.kind != sim::ObstacleShape::Kind::kPlane) {
      each_object_.emplace_back(std::vector{o}, OverTheTable(scene, options.planner));
    }
  }
  kin_.SyncPositions(world);
  // which way joint 1 turns the tool about the base axis
  sim::ArmVector turned = kin_.home();
  turned[0] += 0.1;
  kin_.SetQ(turned);
  const Eigen::Vector3d p_turned = kin_.ToolPosition();
  kin_.SetQ(kin_.home());
  p_home_ = kin_.ToolPosition();
  R_home_ = kin_.ToolRotation();
  home_bearing_ = std::atan2(p_home_.y() - scene.robot_xy[1], p_home_.x() - scene.robot_xy[0]);
  const double moved = std::atan2(p_turned.y() - scene.robot_xy[1], p_turned.x() - scene.robot_xy[0]);
  turn_sign_ = std::remainder(moved - home_bearing_, 2.0 * M_PI) > 0.0 ? 1.0 : -1.0;
}

sim::ArmVector PhysicalStages::TurnedHome(double bearing) const {
  // the shortest turn that keeps joint 1 inside its range (with the check's margin and room
  // for the approach), else the other way round
  const double turn = turn_sign_ * std::remainder(bearing - home_bearing_, 2.0 * M_PI);
  const double lo = kin_.limits().lo[0] + 0.5, hi = kin_.limits().hi[0] - 0.5;
  sim::ArmVector q = kin_.home();
  for (const double t : {turn, turn - std::copysign(2.0 * M_PI, turn)}) {
    if (q[0] + t >= lo && q[0] + t <= hi) {
      q[0] += t;
      return q;
    }
  }
  q[0] += turn;
  return q;
}

HandVolume PhysicalStages::Carrying(const GraspCandidate& g) const {
  HandVolume carrying = hand_;
  carrying.carrying = true;
  carrying.object_radius = object_.FootprintRadius();
  carrying.object_below = g.grasp_height;
  carrying.object_above = object_.height - g.grasp_height;
  return carrying;
}

double PhysicalStages::SafeHeight() const {
  return scene_.table.height + std::max(options_.safe_height, object_.height + 0.12);
}

std::vector<GraspCandidate> PhysicalStages::Grasps() {
  std::array<double, 2> widths = {0.0, 0.0};
  const double clear_ahead = hand_.Front() + options_.planner.clearance + 0.005;
  std::vector<GraspCandidate> out =
      SideGrasps(scene_, object_, {start_[0], start_[1]}, options_.grasp, &world_, &widths, clear_ahead);
  grasp_refusal_.reset();
  const GraspOptions& g = options_.grasp;
  if (out.empty() && widths[1] > 0.0) {
    // every heading was dropped for its widths: the hand cannot close on the object anywhere
    grasp_refusal_ = Refusal{RelocationStatus::kNoGraspWidth, Stage::kPlanning,
                             Format("no height of %s fits the hand's opening from the side: it is %.1f to %.1f cm across "
                                    "(the hand takes %.1f to %.1f cm, %.0f cm above the table and 2 cm below the top)",
                                    object_.name.c_str(), 100 * widths[0], 100 * widths[1], 100 * g.min_width,
                                    100 * g.max_width, 100 * g.min_height),
                             {}};
  }
  return out;
}

std::optional<std::vector<std::string>> PhysicalStages::Corridor(const GraspCandidate& g) {
  const ToolState pre{g.pre_grasp, g.yaw}, grasp{g.grasp, g.yaw}, lift{g.lift, g.yaw};
  if (!table_only_.SegmentValid(pre, grasp, hand_) || !table_only_.SegmentValid(grasp, lift, Carrying(g))) {
    return std::nullopt;
  }
  const HandVolume going_in = hand_.AtTheObject();
  std::set<std::string> in_way;
  for (int i = 0; i <= kCorridorSamples; ++i) {
    const double u = static_cast<double>(i) / kCorridorSamples;
    const ToolState s{pre.p + u * (grasp.p - pre.p), g.yaw};
    for (const CartesianPlanner& single : each_object_) {
      if (const std::optional<std::string> hit = single.Collides(s, going_in)) in_way.insert(*hit);
    }
  }
  return std::vector<std::string>(in_way.begin(), in_way.end());
}

StageResult<ToolPaths> PhysicalStages::PlanApproach(const GraspCandidate& g) {
  // home -> above the pre-grasp -> pre-grasp -> grasp, then the lift
  const ToolState pre{g.pre_grasp, g.yaw};
  const ToolState above_pre{Eigen::Vector3d(pre.p.x(), pre.p.y(), SafeHeight()), g.yaw};
  // far from home's bearing: start from home turned to face the pre-grasp
  ToolPaths paths;
  paths.start_p = p_home_;
  paths.start_R = R_home_;
  const double bearing = std::atan2(pre.p.y() - scene_.robot_xy[1], pre.p.x() - scene_.robot_xy[0]);
  if (std::abs(std::remainder(bearing - home_bearing_, 2.0 * M_PI)) > options_.turn_beyond) {
    paths.transit_to = TurnedHome(bearing);
    kin_.SetQ(*paths.transit_to);
    paths.start_p = kin_.ToolPosition();
    paths.start_R = kin_.ToolRotation();
    kin_.SetQ(kin_.home());
  }
  const PlanResult to_pre = with_object_.Plan(ToolState{paths.start_p, g.yaw}, above_pre, hand_);
  if (to_pre.status != PlanStatus::kOk || !with_object_.SegmentValid(above_pre, pre, hand_)) {
    return StageResult<ToolPaths>::Refused(
        {RelocationStatus::kNoPath, Stage::kPlanning,
         std::string("no collision-free tool path to the pre-grasp (") + PlanStatusName(to_pre.status) + ")", {}});
  }
  std::vector<ToolState> approach(to_pre.waypoints.begin() + 1, to_pre.waypoints.end());
  approach.push_back(pre);
  approach.push_back({g.grasp, g.yaw});
  paths.phases = {approach, {{g.lift, g.yaw}}};
  return StageResult<ToolPaths>::Ok(std::move(paths));
}

PlanResult PhysicalStages::ArcCarry(const ToolState& start, const ToolState& goal, const HandVolume& carrying) const {
  // a carry that turns far about the base: up above every other object, then round the base
  // axis at a radius going from the start's to the goal's, the hand's heading turning with the
  // bearing, then down to the goal
  PlanResult out;
  const double bx = scene_.robot_xy[0], by = scene_.robot_xy[1];
  const double b0 = std::atan2(start.p.y() - by, start.p.x() - bx), b1 = std::atan2(goal.p.y() - by, goal.p.x() - bx);
  const double turn = std::remainder(b1 - b0, 2.0 * M_PI);
  if (std::abs(turn) < options_.arc_carry_beyond) return out;
  const double r0 = std::hypot(start.p.x() - bx, start.p.y() - by), r1 = std::hypot(goal.p.x() - bx, goal.p.y() - by);
  const double rel0 = std::remainder(start.yaw - b0, 2.0 * M_PI), rel1 = std::remainder(goal.yaw - b1, 2.0 * M_PI);
  // high enough that the carried object passes over every other object (those set down on the
  // way round included)
  double top = scene_.table.height;
  for (const scene::ObjectSpec* o : scene_.Objects()) {
    if (o->name != object_.name) top = std::max(top, scene_.table.height + o->height);
  }
  const double z = std::max(goal.p.z(), top + carrying.object_below + options_.arc_carry_clearance);
  const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(turn) / 0.35)));
  std::vector<ToolState> way = {start, ToolState{Eigen::Vector3d(start.p.x(), start.p.y(), z), start.yaw}};
  for (int i = 1; i <= steps; ++i) {
    const double u = static_cast<double>(i) / steps, b = b0 + u * turn, r = r0 + u * (r1 - r0);
    way.push_back(ToolState{Eigen::Vector3d(bx + r * std::cos(b), by + r * std::sin(b), z), b + rel0 + u * (rel1 - rel0)});
  }
  way.back().yaw = goal.yaw;
  if (z > goal.p.z() + 1e-6) {
    way.back().p = Eigen::Vector3d(goal.p.x(), goal.p.y(), z);
    way.push_back(goal);
  } else {
    way.back() = goal;
  }
  for (size_t i = 0; i + 1 < way.size(); ++i) {
    if (!without_object_.SegmentValid(way[i], way[i + 1], carrying)) return out;
  }
  out.status = PlanStatus::kOk;
  out.waypoints = std::move(way);
  return out;
}

StageResult<ToolPaths> PhysicalStages::PlanTransfer(const GraspCandidate& g, const Destination& d) {
  return PlanCarry(g, d, false);
}

std::optional<ToolPaths> PhysicalStages::PlanTransferAround(const GraspCandidate& g, const Destination& d) {
  StageResult<ToolPaths> r = PlanCarry(g, d, true);
  return r.value;
}

StageResult<ToolPaths> PhysicalStages::PlanCarry(const GraspCandidate& g, const Destination& d, bool around) {
  // the place: the same grasp height above the destination, approached along its bearing turned
  // by the arm's approach heading (and further when the place is near the base)
  const double table = scene_.table.height, safe = SafeHeight();
  const double dx = d[0] - scene_.robot_xy[0], dy = d[1] - scene_.robot_xy[1];
  double place_yaw = std::atan2(dy, dx) + (std::hypot(dx, dy) < options_.near_place ? options_.near_place_turn : 0.0);
  if (scene_.Arm().approach_heading != 0.0) place_yaw += scene_.Arm().approach_heading;
  const Eigen::Vector3d place_p(d[0], d[1], table + g.grasp_height + 0.004);
  const ToolState place{place_p, place_yaw};
  const ToolState above_place{Eigen::Vector3d(place_p.x(), place_p.y(), safe), place_yaw};
  const Eigen::Vector3d back_dir(std::cos(place_yaw), std::sin(place_yaw), 0.0);
  const ToolState retreat{place_p - options_.grasp.standoff * back_dir, place_yaw};
  const ToolState above_retreat{Eigen::Vector3d(retreat.p.x(), retreat.p.y(), safe), place_yaw};
  const HandVolume carrying = Carrying(g);
  // Lifted with something just ahead that the hand's full volume would reach: back out along
  // the approach first, the hand closed on the object reaching no farther than at the grasp.
  ToolState start{g.lift, g.yaw};
  std::vector<ToolState> to_place;
  if (without_object_.Collides(start, carrying)) {
    const Eigen::Vector3d back(std::cos(g.yaw), std::sin(g.yaw), 0.0);
    const ToolState backed{g.lift - options_.grasp.standoff * back, g.yaw};
    if (without_object_.SegmentValid(start, backed, carrying.AtTheObject()) && !without_object_.Collides(backed, carrying)) {
      to_place.push_back(backed);
      start = backed;
    }
  }
  const PlanResult carry = around ? ArcCarry(start, above_place, carrying) : without_object_.Plan(start, above_place, carrying);
  if (around && carry.status != PlanStatus::kOk) {
    return StageResult<ToolPaths>::Refused({RelocationStatus::kNoPath, Stage::kPlanning, "no arc round the base", {}});
  }
  if (carry.status != PlanStatus::kOk || !without_object_.SegmentValid(above_place, place, carrying)) {
    Refusal r{RelocationStatus::kNoPath, Stage::kPlanning,
              std::string("no collision-free carry (") + PlanStatusName(carry.status) + ")", {}};
    if (!carry.blocking.empty()) r.blockers = {carry.blocking};
    return StageResult<ToolPaths>::Refused(std::move(r));
  }
  ToolPaths paths;
  paths.start_p = g.lift;
  paths.start_R = SideGraspRotation(g.yaw);
  to_place.insert(to_place.end(), carry.waypoints.begin() + 1, carry.waypoints.end());
  to_place.push_back(place);
  paths.phases = {to_place, {retreat, above_retreat}};
  return StageResult<ToolPaths>::Ok(std::move(paths));
}

CheckedPhase PhysicalStages::CheckPhase(const sim::ArmVector& q0, const Eigen::Vector3d& p0,
                                        const Eigen::Matrix3d& R0, const std::vector<ToolState>& states) {
  // each phase starts and ends at rest: timed at the brisk speeds if the check passes them,
  // else at the careful ones (whose failure is the one reported)
  const std::vector<ToolSpeed> speeds = {{options_.fast_linear_speed, options_.fast_angular_speed},
                                         {options_.linear_speed, options_.angular_speed},
                                         {options_.careful_linear_speed, options_.careful_angular_speed}};
  return CheckAtSpeeds(
      speeds, [&](const ToolSpeed& s) { return PathThrough(p0, R0, states, s); },
      [&](const control::CartesianPath& path) { return RunCheck(q0, path); }, stpik_.options(),
      options_.fast_timing_error_share);
}

StageResult<CheckedMove> PhysicalStages::CheckPhases(const sim::ArmVector& q0, const ToolPaths& paths,
                                                     const std::vector<const char*>& names) {
  CheckedMove move;
  sim::ArmVector q = q0;
  Eigen::Vector3d p = paths.start_p;
  Eigen::Matrix3d R = paths.start_R;
  for (size_t i = 0; i < paths.phases.size(); ++i) {
    move.phases.push_back(CheckPhase(q, p, R, paths.phases[i]));
    const control::TrackResult& check = move.phases.back().check;
    if (!check.ok()) return StageResult<CheckedMove>::Refused(RefusedByCheck(names[i], check));
    q = check.q.back();
    p = paths.phases[i].back().p;
    R = SideGraspRotation(paths.phases[i].back().yaw);
  }
  return StageResult<CheckedMove>::Ok(std::move(move));
}

control::TrackResult PhysicalStages::RunCheck(const sim::ArmVector& q0, const control::CartesianPath& path) {
  return memo_ != nullptr ? memo_->Check(stpik_, q0, path) : control::Check(stpik_, q0, path);
}

control::TrackResult PhysicalStages::RunJointLine(const sim::ArmVector& q0, const sim::ArmVector& q1, double speed) {
  return memo_ != nullptr ? memo_->CheckJointLine(stpik_, q0, q1, speed) : control::CheckJointLine(stpik_, q0, q1, speed);
}

Refusal PhysicalStages::RefusedByCheck(const char* phase, const control::TrackResult& check) const {
  Refusal r;
  r.status = StatusOf(check.status);
  r.stage = Stage::kCheck;
  r.detail = Format("STPIK check, %s at %.1f s: ", phase, check.time) + check.reason;
  // the objects that held the arm: moving them (all) opens this approach
  for (const std::string& name : check.held_by) {
    if (name != object_.name && scene_.Find(name) != nullptr) r.blockers.push_back(name);
  }
  return r;
}

StageResult<CheckedMove> PhysicalStages::CheckApproach(const ToolPaths& paths) {
  stpik_.SetObstacles(all_, {object_.name});
  if (!paths.transit_to) return CheckPhases(kin_.home(), paths, {"approach", "lift"});
  // the turn about the base, in joint space at the homing speed, then the approach from there
  control::TrackResult transit = RunJointLine(kin_.home(), *paths.transit_to, options_.homing_speed);
  if (!transit.ok()) return StageResult<CheckedMove>::Refused(RefusedByCheck("turn", transit));
  StageResult<CheckedMove> move = CheckPhases(*paths.transit_to, paths, {"approach", "lift"});
  if (move.ok()) move.value->transit = std::move(transit);
  return move;
}

StageResult<CheckedMove> PhysicalStages::CheckTransfer(const CheckedMove& approach, const ToolPaths& paths,
                                                       const Destination& d) {
  // the retreat starts with the open fingers around the set-down object: it stays out of the
  // clearance tasks (as in the physics run, where any contact with it still fails)
  stpik_.SetObstacles(all_, {object_.name});
  StageResult<CheckedMove> move = CheckPhases(approach.phases.back().check.q.back(), paths, {"carry", "retreat"});
  if (!move.ok()) return move;
  // then home in joint space, at the homing speed, clear of the object where it now stands
  std::vector<sim::ObstacleShape> placed = all_;
  const Eigen::Vector3d shift(d[0] - start_[0], d[1] - start_[1], 0.0);
  for (sim::ObstacleShape& o : placed) {
    if (o.name != object_.name) continue;
    o.a_W += shift;
    o.b_W += shift;
  }
  stpik_.SetObstacles(placed);
  control::TrackResult& homing = move.value->homing;
  homing = RunJointLine(move.value->phases.back().check.q.back(), kin_.home(), options_.homing_speed);
  stpik_.SetObstacles(all_, {object_.name});
  if (!homing.ok()) return StageResult<CheckedMove>::Refused(RefusedByCheck("homing", homing));
  return move;
}

std::optional<Refusal> PhysicalStages::Execute(const GraspCandidate& g, const CheckedMove& approach,
                                               const CheckedMove& transfer, const Destination& d,
                                               std::vector<sim::ArmVector>* trajectory) {
  // the state to go back to after a failed attempt (saved before the first one: a full mjData
  // copy costs more than a refusal in planning)
  if (!before_) before_ = world_.Save();
  MovePlan plan;
  plan.object = object_.name;
  plan.spec = &object_;
  plan.grasp_height = g.grasp_height;
  plan.start_z = start_[2];
  plan.destination = d;
  plan.approach = &approach;
  plan.transfer = &transfer;
  PhysicsRun run = ExecuteAdjudicated(scene_, options_, world_, kin_, all_, plan, *before_);
  simulated_ += run.simulated;
  margins_ = run.margins;
  if (run.ok()) {
    *trajectory = std::move(run.trajectory);
    record_ = std::move(run.record);
    grip_ = run.grip;
    return std::nullopt;
  }
  world_.SetWeld(object_.name, false);
  world_.Restore(*before_);
  return Refusal{run.status, Stage::kPhysics, run.detail, {}};
}

void PhysicalStages::SetDown(const Destination& d) {
  world_.PlaceBody(object_.name, {d[0], d[1], scene_.table.height + 0.5 * object_.height});
}

}  // namespace qtree::motion
