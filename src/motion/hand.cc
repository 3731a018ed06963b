// The hand's control during a move.
#include "motion/hand.h"

#include <Eigen/Core>

#include <array>
#include <vector>

#include "motion/run_watch.h"

namespace qtree::motion {

std::set<std::string> Hand::On(const std::string& object) const {
  std::set<std::string> fingers;
  const std::string& prefix = world_.arm().finger_prefix;
  for (const sim::Contact& c : world_.Contacts()) {
    if (c.body1 == object && c.body2.rfind(prefix, 0) == 0) fingers.insert(c.body2);
    if (c.body2 == object && c.body1.rfind(prefix, 0) == 0) fingers.insert(c.body1);
  }
  return fingers;
}

void Hand::Hold(int k, double stiffness) {
  if (held_.insert(k).second) world_.HoldFinger(k, stiffness);
}

void Hand::Release() {
  if (!held_.empty()) world_.ReleaseFingers();
  held_.clear();
}

// The finger the description names first (the Jaco2's finger 1, the single finger facing the
// pair 2 and 3) is held as soon as it touches the object: the pair, together twice its force,
// would push it back to its open stop with the object against it (off the tool centre, and
// still touching the open hand at the retreat).
void Hand::Close(const std::string& object, double to, double seconds, double stiffness) {
  const bool hold = stiffness > 0.0;
  const std::string& first = world_.arm().finger_hold_first;
  const int drives = static_cast<int>(world_.FingerQ().size());
  const int steps = static_cast<int>(seconds / world_.model()->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    if (hold && !first.empty() && !held(0) && On(object).count(first) > 0) Hold(0, stiffness);
    for (int k = 0; k < drives; ++k) {
      if (!hold || !held(k)) world_.SetFingerTarget(k, to * (i + 1) / steps);
    }
    world_.Step(1);
  }
  if (!hold) return;
  for (int k = 0; k < drives; ++k) Hold(k, stiffness);
}

// The fingers centre the object between them on the table: it moves until they have.
void Hand::Settle(const std::string& object) {
  sim::World& world = world_;
  const int hand = world.BodyId(world.arm().hand), body = world.BodyId(object);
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

// A ramp from the closing target would first squeeze the object, and push it out of the hand
// along the approach: the fingers open from where they are.
void Hand::Open(double seconds) {
  Release();
  const std::vector<double> from = world_.FingerQ();
  const int steps = static_cast<int>(seconds / world_.model()->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    for (int k = 0; k < static_cast<int>(from.size()); ++k) {
      world_.SetFingerTarget(k, from[k] * (1.0 - static_cast<double>(i + 1) / steps));
    }
    world_.Step(1);
  }
}

}  // namespace qtree::motion
