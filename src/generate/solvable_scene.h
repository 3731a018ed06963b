// Scenes with a known optimum: layouts drawn by scene::GenerateChainScene, kept when the motion
// layer (planning and the STPIK check, or physics too) finds their unique optimum at the level
// asked for. Above `oracle` in the module order: it asks the physics-backed oracle.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "taskplan/oracle.h"

namespace qtree::generate {

// What to generate.
struct SolvableOptions {
  int obstacles = 8;     // N
  int level = 4;         // L: tree level of the unique optimum (relocations, the target's included)
  uint64_t seed = 1;     // the first layout's seed; later draws derive theirs from it
  bool physics = false;  // also run every move in MuJoCo (else planning and the STPIK check)
  int max_draws = 20;    // layouts tried before giving up
  int threads = 2;       // oracle worlds answering a batch at once
  std::string meshes;    // a folder of household meshes (assets/): cylinders of the layouts made meshes ("": none)

  // Throws InputError naming the first bad field.
  void Validate() const;
};

// How one drawn layout fared.
struct DrawReport {
  int draw = 0;              // 1-based
  uint64_t layout_seed = 0;  // GenerateChainScene's seed
  bool kept = false;
  std::string verdict;       // why it was kept or refused ("optimum at level 3", ...)
  int oracle_calls = 0;
  double seconds = 0.0;      // wall time of its check
};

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
