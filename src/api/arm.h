// Arms: a description (mjcf/<arm>.yaml) read and checked against its MJCF. Not installed yet:
// its report is the sim module's (the public API gets its own type with the arm issue).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/arm_check.h"

namespace qtree::api {

// What `qtree arm check` reports: the joints with their limits and speeds, the tool at home.
using ArmReport = sim::ArmCheckReport;

// Reads an arm's description and checks it against its MJCF (`qtree arm check`); throws
// InputError naming the description's file, the line and every problem.
ArmReport CheckArm(const std::string& description);

// `qtree arm home`: where to look for a level home.
struct ArmHomeOptions {
  double out = 0.5;     // m from the base axis
  double up = 0.25;     // m above the base
  uint64_t seed = 1;    // the draws of the start configurations
  int tries = 60;       // start configurations
  int candidates = 3;   // the widest-margin level poses whose side-grasp band is mapped
};

// A level home proposed for an arm: the pose, its margins and the band mapped from it.
struct ArmHomeCandidate {
  std::vector<double> q;     // rad, the arm's joints
  double heading_deg = 0.0;  // the tool's approach off the bearing from the base
  double margin = 0.0;       // the smallest share of a joint's range left
  int lines_tracked = 0, lines_tried = 0;  // trial approaches from it (over and down to a side
                                           // grasp) the STPIK tracked
  sim::ReachBand band;       // mapped with this pose as home
  double best_heading_deg = 0.0;  // the heading whose band is widest at every height
  double best_width = 0.0;        // m: that band's width (the narrowest height's)
  double best_lo = 0.0, best_hi = 0.0;  // m
  std::string keyframe;      // the MJCF line to paste into <keyframe>
};

struct ArmHomeReport {
  std::string description, name;
  ArmHomeOptions options;
  int level = 0;                            // start configurations that reached a level pose clear of all
  std::vector<ArmHomeCandidate> candidates; // widest band first
  std::string ToText() const;
  std::string ToJson() const;
};

// Proposes a level home for the arm of `description` (its own home is not used but to load the
// model): a seeded search, the 12 widest-margin level poses tried with approaches
// (control::kHomeTrial*), then the band from each of the best `candidates`: most approaches
// tracked first, then the widest band. Throws InputError as
// CheckArm does for a description its MJCF contradicts; progress on stderr.
ArmHomeReport FindArmHome(const std::string& description, const ArmHomeOptions& options);

}  // namespace qtree::api
