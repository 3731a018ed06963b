// An arm's description checked against its MJCF: every name it gives found where it says, the
// joints a chain in the order given, the tool on the hand, the links covered by collision
// capsules; and what the arm is, read from the model (limits, speeds, the tool at home).
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

#include "scene/arm_description.h"
#include "sim/world.h"

namespace qtree::sim {

struct ArmJointFigures {
  std::string name;
  std::string type;            // "hinge" or "slide"
  double lo = 0.0, hi = 0.0;   // the MJCF's range (rad, m for a slide)
  double max_speed = 0.0;      // the description's (rad/s)
  double held_speed = 0.0;     // rad/s: the speed at which the joint's damping takes all its
                               // actuator's force (0: no damping or no force limit)
  int capsules = 0;            // collision capsules (or cylinders) on the body it turns
};

// Where an arm takes a side grasp (the tool level, its approach horizontal, the fingers closing
// horizontally), mapped by control::MapSideGraspBand.
struct ReachBand {
  struct Row {
    double height = 0.0;           // m above the base (the table top, where the arm stands on it)
    double heading = 0.0;          // rad: the approach's heading off the bearing from the base
    double lo = 0.0, hi = 0.0;     // m from the base axis; lo > hi when none was reached
    std::string stop_out, stop_in; // why the walk stopped beyond hi and below lo
  };
  std::vector<Row> rows;
  // At every height the first heading (the radial approach) reaches each distance in [lo, hi]
  // (m); lo > hi: none.
  double lo = 0.0, hi = 0.0;

  // Each height's line of headings and distances ("    0.07 m up:  +0 deg 0.48 .. 0.97 ... m").
  std::string RowsText() const;
  nlohmann::ordered_json ToJson() const;  // {"measured": [lo, hi], "rows": [...]}
};

struct ArmCheckReport {
  std::string description, name, mjcf;
  std::vector<ArmJointFigures> joints;
  std::array<double, 3> tool_at_home = {0.0, 0.0, 0.0};  // m, the MJCF's frame
  double tool_reach_at_home = 0.0;  // m: horizontal distance of the tool from the first joint at home
  double min_width = 0.0, max_width = 0.0;  // m: the hand's widths held by friction
  std::array<double, 2> stated_reach = {0.0, 0.0};  // m: the description's band (reach)
  ReachBand reach;                  // measured (empty rows: not mapped)
  // The planner's volume of the hand (motion::PlannerHand): the description's figures when it
  // states them, else these capsules
  scene::ArmDescription::PlannerHandFigures planner_hand;
  std::vector<HandPart> hand_parts;

  std::string ToText() const;  // what `qtree arm check` prints
  std::string ToJson() const;  // `qtree arm check --json`
  std::string PlannerHandText() const;  // the planner's hand's line of ToText
};

// Checks the description against its MJCF; throws InputError naming the description's file and
// the line of each key whose names the model contradicts (every problem found), or the MJCF's
// own compile error at the `mjcf` key's line.
ArmCheckReport CheckArmModel(const scene::ArmDescription& arm);

// The MJCF keyframe `<key name="NAME" qpos=".." ctrl=".."/>` of the world's model with the arm
// at `q` (its first dof() entries), every other joint at 0 (the fingers open) and every
// actuator's target its joint's position.
std::string KeyframeXml(const World& world, const std::vector<double>& q, const std::string& name);

}  // namespace qtree::sim
