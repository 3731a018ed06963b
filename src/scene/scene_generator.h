// Random cluttered scenes, and writing a SceneSpec back as YAML.
#pragma once

#include <cstdint>
#include <string>

#include "scene/scene_spec.h"

namespace qtree::scene {

// A random valid scene: the target at the back of the table, `obstacles` cylinders and boxes
// packed around it, a relocation slot for each up to 8. Throws InputError for N outside 1..16.
SceneSpec GenerateScene(int obstacles, uint64_t seed);

// The scene as a YAML file that LoadScene reads back to the same spec (cylinders and boxes).
std::string SceneToYaml(const SceneSpec& scene, const std::string& header_comment);

}  // namespace qtree::scene
