// What `scene generate --level` asks, and how each drawn layout fared: the generator's own
// structs (generate/solvable_scene.h), which the API hands to its callers as they are.
#pragma once

#include <cstdint>
#include <string>

namespace qtree {

// A layout whose unique optimum has a level.
struct GenerateOptions {
  int obstacles = 8;     // N
  int level = 4;         // L: tree level of the unique optimum (relocations, the target's included)
  uint64_t seed = 1;     // the first layout's seed; later draws derive theirs from it
  bool physics = false;  // also run every move in MuJoCo (else planning and the STPIK check)
  int max_draws = 20;    // layouts tried before giving up
  int threads = 2;       // oracle worlds answering a batch at once
  std::string meshes;    // a folder of household meshes (assets/): cylinders of the layouts made meshes ("": none)
  std::string arm;       // a bundled arm by name ("jaco2", "panda"; "": the Jaco2)
};

// How one drawn layout fared.
struct GenerateDraw {
  int draw = 0;              // 1-based
  uint64_t layout_seed = 0;  // the layout generator's seed
  bool kept = false;
  std::string verdict;       // why it was kept or refused ("optimum at level 3", ...)
  int oracle_calls = 0;
  double seconds = 0.0;      // wall time of its check
};

}  // namespace qtree
