// The verdict of a move executed in physics: the grip held, the object lifted and placed
// upright, nothing else moved, no unplanned contact; each quantity into the run's margins.
#pragma once

#include <array>
#include <map>
#include <string>

#include "motion/physics_run.h"
#include "sim/world.h"

namespace qtree::motion {

// Held by friction: no more than a little slip and turn in the hand from closing to opening
// (a weld's figures are reported, not judged).
void JudgeGrip(const RelocationOptions& o, PhysicsRun* run);

// Contacts decide, once what was touched has come to rest: nobody else moved, no unplanned
// contact, lifted (its highest point `top`), placed upright.
void JudgeEnd(sim::World& phys, const MovePlan& plan, const std::map<std::string, std::array<double, 3>>& start_pos,
              double top, const RelocationOptions& o, PhysicsRun* run);

}  // namespace qtree::motion
