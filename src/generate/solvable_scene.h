// Scenes with a known optimum: layouts drawn by scene::GenerateChainScene, kept when the motion
// layer (planning and the STPIK check, or physics too) finds their unique optimum at the level
// asked for. Above `oracle` in the module order: it asks the physics-backed oracle.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/generate_options.h"
#include "scene/scene_spec.h"
#include "taskplan/oracle.h"

namespace qtree::generate {

// What to generate, and how one drawn layout fared (common/generate_options.h).
using SolvableOptions = qtree::GenerateOptions;
using DrawReport = qtree::GenerateDraw;

// Throws InputError naming the first bad field of the options.
void ValidateSolvableOptions(const SolvableOptions& options);

// The generated scene and how it was found.
struct SolvableScene {
  bool found = false;           // false: no draw within max_draws had the asked optimum
  scene::SceneSpec scene;       // the kept layout (when found)
  taskplan::Sequence optimum;   // its unique optimal sequence, target last
  std::string proof;            // the certificate: method and what it assumes
  std::vector<DrawReport> draws;
  double seconds = 0.0;         // all draws
};

// Draws layouts until one's optimum, found and proven by the blocker-guided planner on the
// motion layer, is unique and at options.level. `progress` hears of every draw.
SolvableScene GenerateSolvableScene(const SolvableOptions& options,
                                    const std::function<void(const DrawReport&)>& progress = {});

}  // namespace qtree::generate
