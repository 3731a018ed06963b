// An arm as qtree reads it: a small YAML file beside the arm's MJCF (mjcf/<arm>.yaml) naming the
// chain, the tool, the hand and the published figures the MJCF does not hold. Read and checked
// like a scene: every problem with its line.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace qtree::scene {

struct ArmDescription {
  std::string file;                    // the description's path, as given
  std::string name;                    // "jaco2"
  std::string mjcf;                    // the arm's MJCF, absolute (written relative to the description)
  std::vector<std::string> joints;     // the arm's joints, base to hand (chain order)
  std::vector<std::string> actuators;  // a position servo per joint, in the same order
  std::vector<std::string> links;      // the body each joint turns, in the same order
  std::string hand;                    // the body the tool and the fingers hang from
  std::string body_prefix;             // every body of the arm's chain starts with it
  std::string tool_site;               // the tool centre
  std::vector<double> max_speed;       // rad/s per joint: the published joint speeds
  std::string home_key;                // the MJCF keyframe of the home configuration
  std::vector<std::string> finger_actuators;  // the hand's drives
  std::string finger_prefix;           // every body of the fingers starts with it
  double min_width = 0.0, max_width = 0.0;  // m: widths across the fingers a grip holds by friction
  double finger_close = 0.0;           // the drives' target closed (rad or m: past any object held)
  // Held by friction, each finger drive holds where it stopped with this stiffness (N m/rad or
  // N/m), pressing with its servo's force limit, as non-backdrivable finger drives do; 0: plain
  // force-limited servos
  double finger_hold_stiffness = 0.0;
  // a finger body held as soon as it touches the object (its drive the first of the actuators),
  // the others once the closing ends; "" none
  std::string finger_hold_first;
  // m from the base axis: the side-grasp band the scene checks hold objects, slots and p_t,f to
  // (within the band `qtree arm check` measures)
  double reach_min = 0.0, reach_max = 0.0;
  // rad off the bearing from the base: the approach heading the arm takes best (grasps nearest it
  // are tried first, places are approached along it); 0, the radial approach, unless given
  double approach_heading = 0.0;
  // The planner's volume of the hand and wrist (motion::PlannerHand), when the description states
  // it (`planner_hand:`, the Jaco2's): a capsule about the approach axis from `front` ahead of the
  // tool centre to `back` behind it, the wrist's behind it to `wrist_back`; near the object the
  // volume reaches `grasp_reach` ahead (m). Not stated: the hand's, the last link's and the
  // wrist link's collision capsules as they stand at home, and the fingers' open.
  struct PlannerHandFigures {
    bool stated = false;
    double radius = 0.0, front = 0.0, grasp_reach = 0.0, back = 0.0, wrist_radius = 0.0, wrist_back = 0.0;
  } planner_hand;
  std::map<std::string, int> lines;    // each key's line in the file (1-based), for messages

  // The line of a key (0 when the file did not give it).
  int LineOf(const std::string& key) const;
  // Every value read, as text: what a cache key holds of the arm beyond its model.
  std::string Key() const;
  // Whether a body belongs to the arm (its chain or its fingers).
  bool IsArmBody(const std::string& body) const;
};

// Reads and checks a description (the keys, their types and counts, the MJCF file beside it);
// throws InputError naming the file, the line and every problem. The model itself is checked by
// sim::CheckArmModel.
ArmDescription LoadArmDescription(const std::string& path);

// The same, shared (the scenes and worlds that use it hold it).
std::shared_ptr<const ArmDescription> LoadArmDescriptionShared(const std::string& path);

// The description file of a bundled arm by name ("jaco2", "panda"), "" when none has it; and
// their names for messages ("jaco2 or panda").
std::string BundledArmFile(const std::string& name);
std::string BundledArmNames();

// The bundled Jaco2's description (mjcf/j2s7s300.yaml under DataDir()), read once.
const ArmDescription& BundledArm();
std::shared_ptr<const ArmDescription> BundledArmShared();

}  // namespace qtree::scene
