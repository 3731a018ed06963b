// Arms.
#include "api/arm.h"

#include <memory>

#include "common/error.h"
#include "common/files.h"
#include "common/format.h"
#include "control/arm_reach.h"
#include "scene/arm_description.h"
#include "scene/mjcf_composer.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"

namespace qtree::api {

ArmReport CheckArm(const std::string& description) {
  const std::shared_ptr<const scene::ArmDescription> arm = scene::LoadArmDescriptionShared(description);
  ArmReport r = sim::CheckArmModel(*arm);
  // the side-grasp band, mapped on the arm alone (its base on a table at its own height), the
  // hand as at home
  sim::World world(scene::ComposedModel{ReadFile(arm->mjcf), {}, {}, arm});
  world.ResetHome();
  sim::ArmKinematics kin(world);
  r.reach = control::MapSideGraspBand(kin, control::kSideGraspHeights, control::kSideGraspHeadings);
  if (arm->reach_min < r.reach.lo - 1e-9 || arm->reach_max > r.reach.hi + 1e-9) {
    std::string message =
        r.reach.lo <= r.reach.hi
            ? Format("reach: expected within the band measured, %.2f .. %.2f m", r.reach.lo, r.reach.hi)
            : std::string("reach: the arm reaches no level side grasp at every height");
    // each height's radial walk: how far it went and why it stopped
    for (const sim::ReachBand::Row& row : r.reach.rows) {
      if (row.heading != 0.0) continue;
      message += row.lo <= row.hi ? Format("; %.2f m up: %.2f .. %.2f m (beyond: %s)", row.height, row.lo, row.hi,
                                           row.stop_out.empty() ? "the walk's end" : row.stop_out.c_str())
                                  : Format("; %.2f m up: %s", row.height, row.stop_out.c_str());
    }
    throw InputError({InputProblem{arm->file, arm->LineOf("reach"), 0, message}});
  }
  return r;
}

}  // namespace qtree::api
