// Drawing a perturbed world.
#include "scene/perturb.h"

#include <string>

#include "common/rng.h"

namespace qtree::scene {

SceneSpec PerturbScene(const SceneSpec& scene, uint64_t seed, double scale) {
  SceneSpec w = scene;
  if (scale == 0.0) return w;
  const UncertaintySpec& u = scene.uncertainty;
  Rng rng(seed);
  // a factor drawn in [lo, hi], widened about 1; an offset drawn in [-bound, bound]
  auto factor = [&](const std::array<double, 2>& range) { return 1.0 + scale * (rng.Uniform(range[0], range[1]) - 1.0); };
  auto offset = [&](double bound) { return scale * rng.Uniform(-bound, bound); };
  w.name = scene.name + "-w" + std::to_string(seed);
  w.table.friction *= factor(u.friction);
  w.table.height += offset(u.table_height);
  w.physics.contact_time_scale *= 1.0 + offset(u.contact);
  for (ObjectSpec* o : w.MutableObjects()) {
    o->friction *= factor(u.friction);
    o->mass *= factor(u.mass);
    o->xy[0] += offset(u.position);
    o->xy[1] += offset(u.position);
    o->yaw += offset(u.yaw);
  }
  return w;
}

}  // namespace qtree::scene
