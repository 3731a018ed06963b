// Every option that changes the motion layer's answers, written out: what the physics oracle's
// persistent cache is keyed by.
#pragma once

#include <string>

#include "motion/relocator.h"

namespace qtree::oracle {

// Every field of the relocation options (grasps, hand volume, planner, STPIK, timing,
// tolerances, physics) and the relocator's answers revision, as one JSON text written from the
// structs' Fields() lists: a changed value or default of any listed field gives another text.
std::string SerializeOptions(const motion::RelocationOptions& options);

}  // namespace qtree::oracle
