// A plan leaving qtree as what an arm's controller takes: each move's timed joint path.
#pragma once

#include <string>
#include <vector>

#include "api/options.h"
#include "api/scene.h"

namespace qtree::api {

// What a trajectory export wrote.
struct TrajectoryResult {
  std::string json;  // trajectory.json: the plan, the joint and finger names, each move's samples
  std::string csv;   // trajectory.csv: one row per sample
  int moves = 0;
  int samples = 0;
  double duration = 0.0;  // s of motion, every move's

  template <class V>
  static void Fields(V& v) {
    v("json", &TrajectoryResult::json, "trajectory.json: the plan, the names, each move's samples");
    v("csv", &TrajectoryResult::csv, "trajectory.csv: one row per sample");
    v("moves", &TrajectoryResult::moves, "moves exported");
    v("samples", &TrajectoryResult::samples, "samples, every move's");
    v("duration", &TrajectoryResult::duration, "s of motion, every move's");
  }
};

// Executes the plan file `plan_path` (qtree plan --out) on `scene` in physics again, move by
// move as the plan was verified, and writes into `out_dir` (all or nothing) each move's timed
// joint path: at `options.rate`, the time from the plan's start, the phase, the arm's joint
// positions and velocities as simulated, its servos' targets (what the STPIK commanded), and
// the finger drives' targets and positions. Throws InputError for a bad plan or rate, or a move
// that does not replay where the plan put it.
TrajectoryResult ExportTrajectory(const Scene& scene, const std::string& plan_path, const std::string& out_dir,
                                  const TrajectoryOptions& options = {});

}  // namespace qtree::api
