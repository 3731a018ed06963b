// Fuzz target: a scene file. Any input is loaded or refused with InputError, never more.
#include <cstdint>

#include "common/error.h"
#include "fuzz_util.h"
#include "scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = qtree::fuzz::WriteInput(data, size, ".yaml");
  try {
    qtree::scene::LoadScene(path);
  } catch (const qtree::InputError&) {
  }
  return 0;
}
