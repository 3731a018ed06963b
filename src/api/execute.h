// Execution that watches: a plan run move by move in a "reality" the planner never sees (a
// perturbed world of the scene), the table observed after each move, and a new plan from what
// was observed when a move fails or leaves the table other than planned.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api/options.h"
#include "api/scene.h"
#include "taskplan/oracle.h"

namespace qtree::api {

struct ExecuteOptions {
  uint64_t world_seed = 1;  // the reality's seed (scene/perturb.h)
  double reality = 1.0;     // the reality's perturbation: the scene's uncertainty times this
  int max_replans = 3;      // plans made after the first, at most
  // every plan (the first and each replan) judged in `robust` perturbed worlds of the believed
  // table, drawn from seeds plan_world_seed.. (kept apart from the reality's), and with
  // min_success a move holding in fewer of them refused as fragile (qtree plan --robust)
  int robust = 0;
  double min_success = 0.0;
  uint64_t plan_world_seed = 1000;
  bool quiet = false;       // no progress on stderr
  // Throws OptionError naming the first bad field.
  void Validate() const;
};

// One move executed in reality.
struct ExecutedMove {
  std::string object;
  int plan = 0;               // the plan it belonged to (0: the first)
  bool held = false;          // relocated in reality
  std::string reason;         // when not: the refusal's ("occluded", "no_ik", ...)
  std::vector<std::string> deviations;  // what was observed other than planned after it
};

struct ExecutionRecord {
  std::string scene;
  uint64_t world_seed = 1;
  double reality = 1.0;
  int robust = 0;                        // the plans' perturbed worlds (0: nominal plans)
  double min_success = 0.0;
  bool reached = false;                  // the target was put on p_t,f
  std::vector<ExecutedMove> moves;       // in order, every plan's
  std::vector<taskplan::Sequence> plans; // the first plan and each replan's
  std::string stopped;                   // why it ended without the target ("" when reached)

  std::string ToJson() const;  // `qtree execute --json`
  std::string ToText() const;  // `qtree execute`
};

// Plans `scene` (the search, proven on the kinematic layer, verified in physics), then runs the
// plan in its world of options.world_seed (options.reality times its uncertainty): each move
// asked of that world's physics after the moves done, the objects observed where that world put
// them. A move refused there, an object other than the moved one displaced by more than 5 mm, the
// moved one set down more than 2 cm from where the plan put it, or the target off p_t,f, is a
// deviation: the observed table becomes a scene (each object where it stands, the slots it covers
// taken) and is planned again, up to options.max_replans times. An object tipped over (its axis
// more than 10 deg from vertical) ends the run: a scene cannot say it.
ExecutionRecord Execute(const Scene& scene, const ExecuteOptions& options = {});

}  // namespace qtree::api
