// SceneSpec helpers.
#include "scene/scene_spec.h"

#include <cmath>

namespace qtree::scene {

const char* ShapeName(Shape shape) {
  switch (shape) {
    case Shape::kCylinder: return "cylinder";
    case Shape::kBox: return "box";
    case Shape::kMesh: return "mesh";
  }
  return "?";
}

double ObjectSpec::FootprintRadius() const {
  const bool box_like = shape == Shape::kBox || (shape == Shape::kMesh && mesh_bound_is_box);
  if (box_like) return 0.5 * std::hypot(box[0], box[1]);
  return radius;
}

std::vector<const ObjectSpec*> SceneSpec::Objects() const {
  std::vector<const ObjectSpec*> all{&target};
  for (const ObjectSpec& o : obstacles) all.push_back(&o);
  for (const ObjectSpec& o : fixtures) all.push_back(&o);
  return all;
}

std::vector<ObjectSpec*> SceneSpec::MutableObjects() {
  std::vector<ObjectSpec*> all{&target};
  for (ObjectSpec& o : obstacles) all.push_back(&o);
  for (ObjectSpec& o : fixtures) all.push_back(&o);
  return all;
}

const ObjectSpec* SceneSpec::Find(const std::string& name) const {
  for (const ObjectSpec* o : Objects()) {
    if (o->name == name) return o;
  }
  return nullptr;
}

std::array<double, 3> SceneSpec::RestingCenter(const ObjectSpec& object) const {
  return {object.xy[0], object.xy[1], table.height + 0.5 * object.height};
}

const ArmDescription& SceneSpec::Arm() const { return arm ? *arm : BundledArm(); }

}  // namespace qtree::scene
