// Arms: a description (mjcf/<arm>.yaml) read and checked against its MJCF. Not installed yet:
// its report is the sim module's (the public API gets its own type with the arm issue).
#pragma once

#include <string>

#include "sim/arm_check.h"

namespace qtree::api {

// What `qtree arm check` reports: the joints with their limits and speeds, the tool at home.
using ArmReport = sim::ArmCheckReport;

// Reads an arm's description and checks it against its MJCF (`qtree arm check`); throws
// InputError naming the description's file, the line and every problem.
ArmReport CheckArm(const std::string& description);

}  // namespace qtree::api
