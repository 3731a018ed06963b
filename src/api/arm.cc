// Arms.
#include "api/arm.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include "common/error.h"
#include "common/files.h"
#include "control/arm_reach.h"
#include "scene/arm_description.h"
#include "scene/mjcf_composer.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"

namespace qtree::api {

ArmReport CheckArm(const std::string& description) {
  const std::shared_ptr<const scene::ArmDescription> arm = scene::LoadArmDescriptionShared(description);
  ArmReport r = sim::CheckArmModel(*arm);
  // the side-grasp band, mapped on the arm alone (its base on a table at its own height)
  const sim::World world(scene::ComposedModel{ReadFile(arm->mjcf), {}, {}, arm});
  sim::ArmKinematics kin(world);
  r.reach = control::MapSideGraspBand(kin, control::kSideGraspHeights, control::kSideGraspHeadings);
  if (arm->reach_min < r.reach.lo - 1e-9 || arm->reach_max > r.reach.hi + 1e-9) {
    char band[160];
    if (r.reach.lo <= r.reach.hi) {
      std::snprintf(band, sizeof band, "expected within the band measured, %.2f .. %.2f m (qtree arm check lists it)",
                    r.reach.lo, r.reach.hi);
    } else {
      std::snprintf(band, sizeof band, "the arm reaches no level side grasp from home (qtree arm check lists why)");
    }
    throw InputError({InputProblem{arm->file, arm->LineOf("reach"), 0, std::string("reach: ") + band}});
  }
  return r;
}

}  // namespace qtree::api
