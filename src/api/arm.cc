// Arms.
#include "api/arm.h"

#include "scene/arm_description.h"

namespace qtree::api {

ArmReport CheckArm(const std::string& description) {
  return sim::CheckArmModel(scene::LoadArmDescription(description));
}

}  // namespace qtree::api
