// Every option that changes the motion layer's answers, written out: what the physics oracle's
// persistent cache is keyed by.
#pragma once

#include <string>

#include "motion/relocator.h"

namespace qtree::oracle {

// Every field of the relocation options (grasps, hand volume, planner, STPIK, timing,
// tolerances, physics) and the relocator's answers revision, as one JSON text. A changed value
// or default of any field gives another text; a field added to one of these structs fails to
// compile here until it is written too.
std::string SerializeOptions(const motion::RelocationOptions& options);

}  // namespace qtree::oracle
