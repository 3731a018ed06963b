// Fuzz target: a scene file, and the same bytes as an arm's description (checked against its
// MJCF when it names one). Any input is loaded or refused with InputError, never more.
#include <cstdint>

#include "common/error.h"
#include "fuzz_util.h"
#include "scene/arm_description.h"
#include "scene/scene_loader.h"
#include "sim/arm_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = qtree::fuzz::WriteInput(data, size, ".yaml");
  try {
    qtree::scene::LoadScene(path);
  } catch (const qtree::InputError&) {
  }
  try {
    qtree::sim::CheckArmModel(qtree::scene::LoadArmDescription(path));
  } catch (const qtree::InputError&) {
  }
  return 0;
}
