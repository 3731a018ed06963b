// Settling a scene.
#include "sim/settle.h"

#include <algorithm>
#include <cmath>

namespace qtree::sim {

SettleReport Settle(World& world, const scene::SceneSpec& scene, double seconds) {
  SettleReport report;
  report.seconds = seconds;
  world.ResetHome();
  const std::vector<const scene::ObjectSpec*> objects = scene.Objects();
  std::vector<int> ids;
  std::vector<std::array<double, 3>> start;
  for (const scene::ObjectSpec* o : objects) {
    ids.push_back(world.BodyId(o->name));
    start.push_back(world.BodyPosition(ids.back()));
  }
  const int steps = static_cast<int>(std::lround(seconds / world.model()->opt.timestep));
  world.Step(steps);
  const std::vector<Contact> contacts = world.Contacts();
  for (size_t i = 0; i < objects.size(); ++i) {
    RestingObject r;
    r.name = objects[i]->name;
    r.distance_from_base =
        std::hypot(objects[i]->xy[0] - scene.robot_xy[0], objects[i]->xy[1] - scene.robot_xy[1]);
    const auto p = world.BodyPosition(ids[i]);
    r.moved = std::hypot(p[0] - start[i][0], p[1] - start[i][1], p[2] - start[i][2]);
    r.tilt = world.BodyTilt(ids[i]);
    for (const Contact& c : contacts) {
      const std::string* other = c.body1 == r.name ? &c.body2 : c.body2 == r.name ? &c.body1 : nullptr;
      if (other != nullptr && std::find(r.touching.begin(), r.touching.end(), *other) == r.touching.end()) {
        r.touching.push_back(*other);
      }
    }
    report.objects.push_back(r);
  }
  for (const Contact& c : contacts) {
    if (world.arm().IsArmBody(c.body1) != world.arm().IsArmBody(c.body2)) report.arm_contacts.push_back(c);
  }
  return report;
}

}  // namespace qtree::sim
