// The verdict of a move executed in physics.
#include "motion/physics_verdict.h"

#include <cmath>

#include "common/format.h"
#include "motion/relocator.h"

namespace qtree::motion {

void JudgeGrip(const RelocationOptions& o, PhysicsRun* run) {
  if (run->grip.measured && !run->grip.weld) {
    run->margins.slip.Set(run->grip.slip, o.max_slip);
    run->margins.hand_turn.Set(run->grip.tilt_deg, o.max_hand_tilt_deg);
  }
  if (!run->ok() || run->grip.weld) return;
  if (run->grip.slip > o.max_slip) {
    run->status = RelocationStatus::kGraspSlipped;
    run->detail = Format("the object slipped %.1f mm in the hand (at most %.1f)", 1e3 * run->grip.slip, 1e3 * o.max_slip);
  } else if (run->grip.tilt_deg > o.max_hand_tilt_deg) {
    run->status = RelocationStatus::kGraspSlipped;
    run->detail = Format("the object turned %.1f deg in the hand (at most %.1f)", run->grip.tilt_deg, o.max_hand_tilt_deg);
  }
}

void JudgeEnd(sim::World& phys, const MovePlan& plan, const std::map<std::string, std::array<double, 3>>& start_pos,
              double top, const RelocationOptions& o, PhysicsRun* run) {
  if (run->ok() || run->status == RelocationStatus::kCollision) {
    phys.Step(250);  // let whatever was touched come to rest
    std::string detail;
    const RelocationStatus verdict =
        JudgeOutcome(phys, plan.object, start_pos, top, plan.destination, o, &detail, &run->margins);
    if (verdict == RelocationStatus::kDisturbedOthers || (run->ok() && verdict != RelocationStatus::kFeasible)) {
      run->status = verdict;
      run->detail = detail + (run->detail.empty() ? "" : " (" + run->detail + ")");
    }
  }
  run->grip.placed_tilt_deg = phys.BodyTilt(phys.BodyId(plan.object)) * 180.0 / M_PI;
}

}  // namespace qtree::motion
