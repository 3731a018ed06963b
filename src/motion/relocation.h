// What a relocation is asked with and what it answers: options, statuses, stages, timing.
#pragma once

#include <array>
#include <set>
#include <string>
#include <vector>

#include "common/relocation_status.h"
#include "control/stpik.h"
#include "motion/cartesian_planner.h"
#include "motion/grasp.h"
#include "sim/arm_kinematics.h"

namespace qtree::motion {

// Changes whenever the relocation logic changes its answers (persistent oracle caches made
// before are then rebuilt).
constexpr int kAnswersRevision = 7;

// Options of a relocation; defaults suit the bundled scenes.
struct RelocationOptions {
  GraspOptions grasp;
  PlannerOptions planner;
  control::StpikOptions stpik;
  // Mean tool speed and turn rate along a segment (quintic timing: peaks 1.875 times these).
  // A phase runs briskly (peaks 0.375 m/s, 0.56 rad/s, under the published 36 deg/s of joints
  // 1-4) when the STPIK check passes it so, else carefully.
  double fast_linear_speed = 0.3;        // m/s: tried first (peaks 0.56 m/s)
  double fast_angular_speed = 0.45;      // rad/s
  double linear_speed = 0.2;             // m/s
  double angular_speed = 0.3;            // rad/s
  double careful_linear_speed = 0.1;     // m/s
  double careful_angular_speed = 0.2;    // rad/s
  double homing_speed = 0.55;            // fastest joint going home in joint space (rad/s; published: 0.63)
  // The STPIK check integrates the paths at this rate (Hz); the physics loop runs at the
  // controller's (stpik.rate, 500 Hz). At 250 Hz a joint at full speed moves 3.4 mrad a step,
  // about 2.5 mm at the tool, against 30 mm clearance thresholds.
  double check_rate = 250.0;
  // A brisk or plain timing is taken only if the check's tool stays within this share of the
  // along-path tolerances (30 mm, 10 deg): where a joint runs at its speed limit the tool falls
  // behind its path, in the check and a little more in the physics loop (a 40-object table: 29.3
  // mm in the check, 30 mm in physics). The careful timing keeps the full tolerances.
  double fast_timing_error_share = 0.5;
  double safe_height = 0.24;     // transfers run this high above the table (m)
  // An object whose pre-grasp bearing (from the base axis) is farther than this from the
  // tool's at home is approached from home turned about the base axis (joint 1, continuous)
  // to face it, reached in joint space: the arm's reach is the same at every bearing (rad).
  double turn_beyond = 0.8;
  // A place closer to the base axis than `near_place` is set down with the hand's heading
  // turned `near_place_turn` off the place's bearing (toward larger bearings): a radial set-down
  // and retreat that close fold the elbow and the wrist into their limits (joints 4 and 6),
  // measured on the workspace grid at 0.55 and 0.60 m (m, rad).
  // A carry refused (in planning or in the STPIK check) that turns farther than this about the
  // base axis (rad) is tried again on an arc round it: up above every other object, round at a
  // radius going from the lift's to the place's, the hand's heading turning with the bearing.
  // The straight carry of a far turn passes close to the base, where the arm folds onto itself.
  double arc_carry_beyond = 1.0;
  // The arc's height: the carried object's base this far above the tallest other object (m).
  double arc_carry_clearance = 0.05;
  double near_place = 0.62;
  double near_place_turn = 0.5;
  double close_time = 0.5;       // time to close (and to open) the fingers (s)
  // Held by friction, each finger holds where it stopped with the hand's hold stiffness (its
  // description's fingers.hold_stiffness), pressing with its servo's force limit, as the hand's
  // non-backdrivable finger drives do: the Jaco2's finger 1 from its first touch of the object,
  // fingers 2 and 3 once the closing ends, so that the pair does not push the object and finger
  // 1 back. false: plain force-limited servos.
  bool hold_fingers = true;
  double lift_min = 0.03;        // the object must rise at least this much (m)
  double others_tolerance = 0.005;  // every other object must move less (m)
  double place_tolerance = 0.02;    // the object must end this close to its place (m)
  // Held by friction, the set-down (and the retreat) move by where the object sits in the hand
  // off the tool centre once the fingers hold it, so that it lands on its place: the carry's
  // end is then not the checked one, and the physics judges the moved path.
  bool place_by_grip = true;
  double max_tilt_deg = 3.0;        // and stand upright within this
  // Held by friction alone (no weld): while the hand holds it (fingers closed to fingers
  // opening), the object may shift this little in the hand's frame: its centre (m) and its
  // axis (deg). Under a weld the figures are measured and reported, not judged.
  double max_slip = 0.005;
  double max_hand_tilt_deg = 3.0;
  int physics_attempts = 2;         // approaches tried in physics before giving up
  // A move whose verdict came within this share of one of its limits (a margin's headroom
  // under it, on either side) is run again at `reference_timestep` (the solver tightened to
  // 1e-10, twice the no-slip iterations) and answered with that run's verdict: the band where
  // `qtree scene fidelity` finds the step deciding (its margins moved by at most 0.12 of a limit
  // from 2 to 0.5 ms on scenarios 1, 2 and the kitchen: tests/README.md). 0: every move answered
  // at the scene's physics.
  double adjudicate_band = 0.15;
  double reference_timestep = 0.0005;  // s
  // Objects farther than this from every part of the arm, the fingers and the carried object
  // along the checked paths are held still in physics, their contacts with the table and
  // other objects off (a touch by the arm still shows); <= 0: every object simulated (m).
  double freeze_margin = 0.08;
  bool physics = true;              // execute in MuJoCo (false: planning and STPIK check only)
  // Frames per simulated second kept of every successful execution (Relocation::record), on
  // the scene world's clock; 0: none. Recording changes no answer (not part of a cache key).
  double record_fps = 0.0;
  // Without physics, the answer's trajectory is the joint path the STPIK check took (every
  // check run anew: no check memo, which keeps only a check's last configuration).
  bool keep_checked_path = false;
  // Objects that planning and the STPIK check do not know about (as when perception misses
  // them); the physics still has them, and the contacts judge what the arm did to them.
  std::set<std::string> unperceived;

  // Each field once: visit(name, member, help), in the order of the cache key written from it
  // (oracle/options_key.cc); the comments above give each its meaning and unit.
  template <class V>
  static void Fields(V& v) {
    v("grasp", &RelocationOptions::grasp, "");
    v("planner", &RelocationOptions::planner, "");
    v("stpik", &RelocationOptions::stpik, "");
    v("fast_linear_speed", &RelocationOptions::fast_linear_speed, "");
    v("fast_angular_speed", &RelocationOptions::fast_angular_speed, "");
    v("linear_speed", &RelocationOptions::linear_speed, "");
    v("angular_speed", &RelocationOptions::angular_speed, "");
    v("careful_linear_speed", &RelocationOptions::careful_linear_speed, "");
    v("careful_angular_speed", &RelocationOptions::careful_angular_speed, "");
    v("homing_speed", &RelocationOptions::homing_speed, "");
    v("check_rate", &RelocationOptions::check_rate, "");
    v("fast_timing_error_share", &RelocationOptions::fast_timing_error_share, "");
    v("safe_height", &RelocationOptions::safe_height, "");
    v("turn_beyond", &RelocationOptions::turn_beyond, "");
    v("near_place", &RelocationOptions::near_place, "");
    v("near_place_turn", &RelocationOptions::near_place_turn, "");
    v("arc_carry_beyond", &RelocationOptions::arc_carry_beyond, "");
    v("arc_carry_clearance", &RelocationOptions::arc_carry_clearance, "");
    v("close_time", &RelocationOptions::close_time, "");
    v("hold_fingers", &RelocationOptions::hold_fingers, "");
    v("lift_min", &RelocationOptions::lift_min, "");
    v("others_tolerance", &RelocationOptions::others_tolerance, "");
    v("place_tolerance", &RelocationOptions::place_tolerance, "");
    v("place_by_grip", &RelocationOptions::place_by_grip, "");
    v("max_tilt_deg", &RelocationOptions::max_tilt_deg, "");
    v("max_slip", &RelocationOptions::max_slip, "");
    v("max_hand_tilt_deg", &RelocationOptions::max_hand_tilt_deg, "");
    v("physics_attempts", &RelocationOptions::physics_attempts, "");
    v("adjudicate_band", &RelocationOptions::adjudicate_band, "");
    v("reference_timestep", &RelocationOptions::reference_timestep, "");
    v("freeze_margin", &RelocationOptions::freeze_margin, "");
    v("physics", &RelocationOptions::physics, "");
    v("record_fps", &RelocationOptions::record_fps, "");
    v("keep_checked_path", &RelocationOptions::keep_checked_path, "");
    v("unperceived", &RelocationOptions::unperceived, "");
  }
};

// How a relocation attempt ended and the stage that refused it: one list, shared with the API
// (common/relocation_status.h).
using qtree::RelocationStatus;
using Stage = qtree::RelocationStage;
using qtree::StageName;
using qtree::StatusName;

// What the arm is doing in a recorded frame (its caption).
enum class Phase { kApproach, kGrasp, kLift, kCarry, kPlace, kRetreat, kHome };
// "approach", "grasp", "lift", "carry", "place", "retreat", "home".
const char* PhaseName(Phase phase);

// One recorded frame: the moving coordinates at a frame time.
struct RecordedFrame {
  double time = 0.0;  // on the scene world's clock (s)
  Phase phase = Phase::kApproach;
  std::vector<float> values;  // MotionRecord::qpos_index's coordinates
};

// What a successful execution did, enough to draw it again without simulating it: the
// scene world's joint coordinates that moved (the arm, the fingers, the objects the run let
// move), sampled at the frame times k / fps after its start, and their values at its end.
struct MotionRecord {
  double fps = 0.0;
  std::vector<int> qpos_index;  // into the scene world's qpos
  std::vector<RecordedFrame> frames;
  std::vector<float> end;       // the coordinates when the move ended
  std::array<double, 2> destination = {0.0, 0.0};  // where the object was put
  size_t control_steps = 0;     // of the executed trajectory
  bool empty() const { return qpos_index.empty(); }
};

// A stage's refusal of one way to relocate: why, where, and the objects whose relocation (all
// of them) would open this way (empty: none known).
struct Refusal {
  RelocationStatus status = RelocationStatus::kNoPath;
  Stage stage = Stage::kPlanning;
  std::string detail;
  std::vector<std::string> blockers;
};

// How the hand held the object in a successful execution (physics only), measured in the
// hand's frame from the moment the fingers closed on it to the moment they opened.
struct GripFigures {
  bool measured = false;
  bool weld = false;             // a weld held it too (physics.grasp: weld), not friction alone
  double slip = 0.0;             // largest displacement of the object's centre in the hand (m)
  double tilt_deg = 0.0;         // largest turn of its axis in the hand (deg)
  double placed_tilt_deg = 0.0;  // its tilt from upright where it was put (deg)
  // place_by_grip: how far the set-down was to move by where the object sat in the hand (m),
  // and how far it moved (all of it, half where the check refused all, none where it refused both)
  double set_down_wanted = 0.0;
  double set_down_shift = 0.0;
};

// One quantity a physics verdict reads, against the limit it holds it to.
struct Margin {
  bool measured = false;  // the run got as far as measuring it
  double value = 0.0;
  double limit = 0.0;
  bool at_least = false;  // the value must reach the limit (else stay within it)
  // The value and limit, measured.
  void Set(double v, double l, bool least = false) {
    measured = true;
    value = v;
    limit = l;
    at_least = least;
  }
  // The share of the limit left before the verdict would turn (negative: past it); 1 when
  // there is nothing to compare.
  double Headroom() const;
};

// Each quantity of a move executed in physics beside its limit: how close the verdict came to
// turning. SI units in the struct (m, deg); the JSON names carry the unit it writes (mm, deg).
struct Margins {
  Margin slip;               // m: the object's centre in the hand, fingers closed to opened (max_slip)
  Margin hand_turn;          // deg: its axis in the hand (max_hand_tilt_deg)
  Margin lift;               // m: how high it rose above its start, at least lift_min
  Margin others_moved;       // m: the farthest any other object moved (others_tolerance)
  Margin place_error;        // m: from its place at the end (place_tolerance)
  Margin placed_tilt;        // deg: from upright at the end (max_tilt_deg)
  Margin path_error;         // m: the tool's largest error from its path in closed loop (the loop's tolerance)
  Margin arm_clearance;      // m: the arm's smallest distance to an obstacle it keeps clear of, at least the
                             // STPIK's collision distance (obstacle_minimum)
  Margin solver_iterations;  // the most iterations MuJoCo's solver (and no-slip pass) took in a step (their cap)
  Margin solver_residual;    // the worst scaled improvement or gradient a step's solver stopped at (its tolerance)
  bool held = false;         // the verdict: the move held (feasible)
  // the first run's verdict came within RelocationOptions::adjudicate_band of a limit: these
  // are the reference run's margins, and its verdict the answer
  bool adjudicated = false;

  // Each field once: v(name in JSON, member, factor from the unit above to the JSON's).
  template <class V>
  static void Fields(V& v) {
    v("slip_mm", &Margins::slip, 1e3);
    v("hand_turn_deg", &Margins::hand_turn, 1.0);
    v("lift_mm", &Margins::lift, 1e3);
    v("others_moved_mm", &Margins::others_moved, 1e3);
    v("place_error_mm", &Margins::place_error, 1e3);
    v("placed_tilt_deg", &Margins::placed_tilt, 1.0);
    v("path_error_mm", &Margins::path_error, 1e3);
    v("arm_clearance_mm", &Margins::arm_clearance, 1e3);
    v("solver_iterations", &Margins::solver_iterations, 1.0);
    v("solver_residual", &Margins::solver_residual, 1.0);
  }
  // Whether a quantity the verdict judges came within `band` (a share of its limit) of it.
  bool WithinBand(double band) const;
  bool any() const { return slip.measured || lift.measured || path_error.measured || solver_iterations.measured; }
};

// Per quantity, the one of `a` and `b` closer to its limit (held if either is).
Margins WorseOf(const Margins& a, const Margins& b);

// The answer for one relocation.
struct Relocation {
  bool feasible = false;
  RelocationStatus status = RelocationStatus::kOccluded;
  std::string detail;  // a sentence on what happened
  // Alternatives: each a set of objects whose relocation opens some approach (minimal sets).
  std::vector<std::vector<std::string>> blockers;
  RelocationTiming timing;
  std::vector<sim::ArmVector> trajectory;          // executed joint positions per control step
  double approach_yaw = 0.0;                       // heading of the approach used
  std::array<double, 2> destination = {0.0, 0.0};  // where the object was put
  // an obstacle relocated: the ways of the objects still to move its destination closes
  // (WaysClosedAt); -1 otherwise
  int ways_closed = -1;
  Stage refused_at = Stage::kNone;                 // the stage whose refusal is reported
  MotionRecord record;                             // with RelocationOptions::record_fps
  GripFigures grip;                                // when executed in physics
  Margins margins;                                 // of the last move executed in physics (held or not)
};

}  // namespace qtree::motion
