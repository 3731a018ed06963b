// The world a move runs in.
#include "motion/run_world.h"

#include <algorithm>
#include <array>

#include "control/geometry.h"
#include "control/tracker.h"

namespace qtree::motion {

namespace {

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

}  // namespace

RunWorld::RunWorld(const scene::SceneSpec& scene, const RelocationOptions& o, sim::World& world, sim::ArmKinematics& kin,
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

}  // namespace qtree::motion
