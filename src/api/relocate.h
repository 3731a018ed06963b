// One question to the motion layer: relocate an object after others, and its whole answer.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/options.h"
#include "common/relocation_status.h"
#include "api/scene.h"

namespace qtree::api {

// How a relocation ended (the JSON's "reason": StatusName: "" for kFeasible, else "occluded",
// "no_grasp", ...) and the stage of the motion layer that refused it (StageName: "none",
// "planning", "stpik_check", "physics"): the motion layer's own lists (common/relocation_status.h).
using Status = qtree::RelocationStatus;
using Stage = qtree::RelocationStage;
using qtree::StageName;
using qtree::StatusName;

// How the hand held the object (physics only).
struct Grip {
  bool weld = false;             // a weld held it too (else friction alone)
  double slip_mm = 0.0;          // largest displacement of its centre in the hand (mm)
  double tilt_in_hand_deg = 0.0; // largest turn of its axis in the hand (deg)
  double placed_tilt_deg = 0.0;  // its tilt from upright where it was put (deg)

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("weld", &Grip::weld, "a weld held it too (else friction alone)");
    v("slip_mm", &Grip::slip_mm, "largest displacement of its centre in the hand (mm)");
    v("tilt_in_hand_deg", &Grip::tilt_in_hand_deg, "largest turn of its axis in the hand (deg)");
    v("placed_tilt_deg", &Grip::placed_tilt_deg, "its tilt from upright where it was put (deg)");
  }
};

// One quantity a physics verdict read, beside the limit it held it to: how close the verdict
// came to turning (JSON "margins": {name: {value, limit, headroom}}).
struct MarginFigure {
  std::string name;       // with its unit: slip_mm, hand_turn_deg, lift_mm, others_moved_mm, place_error_mm,
                          // placed_tilt_deg, path_error_mm, arm_clearance_mm, solver_iterations, solver_residual
  double value = 0.0;
  double limit = 0.0;
  bool at_least = false;  // the value must reach the limit (lift, clearance) rather than stay within it
  double headroom = 1.0;  // the share of the limit left (negative: past it)

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("name", &MarginFigure::name, "the quantity, with its unit");
    v("value", &MarginFigure::value, "what was measured");
    v("limit", &MarginFigure::limit, "the verdict's limit");
    v("at_least", &MarginFigure::at_least, "the value must reach the limit rather than stay within it");
    v("headroom", &MarginFigure::headroom, "the share of the limit left (negative: past it)");
  }
};

// Seconds spent by each stage (the motion layer's own struct and field list).
using Timing = qtree::RelocationTiming;

// The recorded motion of an execution (RelocateOptions::record_fps): the scene world's joint
// coordinates that moved, sampled at times k / fps.
struct Motion {
  double fps = 0.0;
  std::vector<int> qpos_index;               // into the scene world's qpos
  std::vector<double> times;                 // per frame (s, the scene world's clock)
  std::vector<std::string> phases;           // per frame: approach, grasp, lift, carry, ...
  std::vector<std::vector<double>> frames;   // per frame, the coordinates of qpos_index

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("fps", &Motion::fps, "frames per simulated second");
    v("qpos_index", &Motion::qpos_index, "into the scene world's qpos");
    v("times", &Motion::times, "per frame (s)");
    v("phases", &Motion::phases, "per frame: approach, grasp, lift, carry, ...");
    v("frames", &Motion::frames, "per frame, the coordinates of qpos_index");
  }
};

// The motion layer's answer to "relocate `object` after `after`".
struct RelocationAnswer {
  std::string object;
  std::vector<std::string> after;
  bool feasible = false;
  Status status = Status::kOccluded;
  std::string reason;              // StatusName(status)
  Stage refused_at = Stage::kNone;
  std::string detail;              // a sentence on what happened
  // Alternatives: the object stays refused until every object of one set is relocated.
  std::vector<std::vector<std::string>> blockers;
  std::array<double, 2> destination = {0.0, 0.0};  // where it was put (feasible)
  // an obstacle relocated: how many ways of the objects still to move it closes there (the
  // approach strips and the target's carry of `placement: keep_ways`)
  std::optional<int> ways_closed;
  bool keep_ways = false;          // the scene's placement
  bool physics = true;             // executed in MuJoCo (else planned and checked only)
  std::optional<Grip> grip;        // measured in physics
  std::vector<MarginFigure> margins;  // of the last move executed in physics, held or not (as far as it got)
  bool adjudicated = false;        // judged again at the reference fidelity: its verdict and margins
  // the arm's joint positions per control step (rad), a column per joint of the arm (6 or 7)
  std::vector<std::vector<double>> trajectory;
  int dof = 7;                     // the arm's joints: the trajectory's columns
  Timing timing;
  Motion motion;                   // empty unless recorded

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("object", &RelocationAnswer::object, "the object asked");
    v("after", &RelocationAnswer::after, "the objects relocated before it");
    v("feasible", &RelocationAnswer::feasible, "the move was proven");
    v("status", &RelocationAnswer::status, "how it ended (Status)");
    v("reason", &RelocationAnswer::reason, "the status's name ('' when feasible)");
    v("refused_at", &RelocationAnswer::refused_at, "the stage that refused it");
    v("detail", &RelocationAnswer::detail, "a sentence on what happened");
    v("blockers", &RelocationAnswer::blockers, "sets of objects: it stays refused until every object of one is relocated");
    v("destination", &RelocationAnswer::destination, "where it was put (m)");
    v("ways_closed", &RelocationAnswer::ways_closed, "an obstacle: the ways of the objects still to move it closes there");
    v("keep_ways", &RelocationAnswer::keep_ways, "the scene's placement is keep_ways");
    v("physics", &RelocationAnswer::physics, "executed in MuJoCo (else planned and checked only)");
    v("grip", &RelocationAnswer::grip, "how the hand held it (physics)");
    v("margins", &RelocationAnswer::margins, "the last move's margins in physics, by name");
    v("adjudicated", &RelocationAnswer::adjudicated, "judged again at the reference fidelity");
    v("trajectory", &RelocationAnswer::trajectory, "the arm's joint positions per control step (rad)");
    v("timing", &RelocationAnswer::timing, "seconds per stage");
    v("motion", &RelocationAnswer::motion, "the recorded motion (record_fps)");
  }

  std::string ToJson() const;  // `qtree relocate --json`
  std::string ToText() const;  // `qtree relocate`
};

// Asks the motion layer (physics unless options.no_physics) to relocate `object` after the
// objects of `after` (each relocated first, in order). Throws InputError when a name is not a
// relocatable object of the scene or a step of `after` is itself infeasible.
// The margins as JSON: {name: {value, limit, headroom}} (a lower bound's limit as "at_least").
nlohmann::ordered_json MarginsJson(const std::vector<MarginFigure>& margins);

// RelocateOptions' physics fidelity: adjudicate_band and reference_step as in PlanOptions.
RelocationAnswer Relocate(const Scene& scene, const std::string& object, const std::vector<std::string>& after,
                          const RelocateOptions& options = {});

}  // namespace qtree::api
