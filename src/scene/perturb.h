// Perturbed worlds: a scene as the world may be rather than as its file says, drawn from the
// scene's uncertainty (`uncertainty:`, UncertaintySpec) by a seed.
#pragma once

#include <cstdint>

#include "scene/scene_spec.h"

namespace qtree::scene {

// The world of `seed`: each object's (target, obstacles, fixtures, in file order) and the table's
// sliding friction and each object's mass times a factor drawn uniformly from the uncertainty's
// range, each object's x, y and yaw and the table's height moved by an offset drawn within +-
// its bound, the contacts' time constants times 1 +- `contact` (PhysicsSpec::contact_time_scale).
// `scale` widens (or narrows) every range about the nominal: a factor f becomes 1 + scale (f - 1),
// an offset scale times itself; at 0 the world is the scene, bit for bit. The same scene, seed and
// scale give the same world on every platform (common/rng.h). The name becomes NAME-wSEED.
SceneSpec PerturbScene(const SceneSpec& scene, uint64_t seed, double scale = 1.0);

}  // namespace qtree::scene
