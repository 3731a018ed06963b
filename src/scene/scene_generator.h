// Random cluttered scenes, and writing a SceneSpec back as YAML.
#pragma once

#include <cstdint>
#include <string>

#include "scene/scene_spec.h"

namespace qtree::scene {

// A random valid scene: the target at the back of the table, `obstacles` cylinders and boxes
// packed around it (past 16 obstacles spread up to 80 deg either side), a relocation slot for
// each up to 8. Throws InputError for N outside 1..60.
// `arm` (a bundled arm's name; "": the Jaco2) stands at the base, its side-grasp band holding the
// objects; InputError for a name no bundled arm has.
SceneSpec GenerateScene(int obstacles, uint64_t seed, const std::string& arm = "");

// The layout a level-L scene is drawn from (not checked with the motion layer: see
// generate/solvable_scene.h): on one ring about the base, the target with a chain of L - 1
// obstacles on its right (each blocks the next one in: an arc end is free), a longer arc on its
// left (L objects, as many as `obstacles` allows), the rest in two rows behind and one in front
// of the left arc (at most 60);
// a table round the arm, relocation slots at the sides and behind, p_t,f inside the ring past
// the chain's end. Names are shuffled. Throws InputError for counts CheckChainCounts refuses or
// a layout that does not fit.
// `arm` (a bundled arm's name; "": the Jaco2) stands at the base; the back row stays inside its
// side-grasp band.
SceneSpec GenerateChainScene(int obstacles, int level, uint64_t seed, const std::string& arm = "");

// The deepest chain the ring holds with room for the slots past it (its objects reach the slots
// round the base: a carry turning far goes on an arc about the base axis).
constexpr int kMaxChainLevel = 9;
// The most obstacles a chain layout takes (the scene loader's limit).
constexpr int kMaxChainObstacles = 60;
// How far round the packed rows go (bearing from the arm's front, rad), on the left and on the
// chain's side: the slots start past them, and the chain's objects reach only the slots within
// about 95 deg of their own bearing (on the right the slots must start at 1.3 rad).
constexpr double kMaxRowBearing = 1.45;
constexpr double kMaxRightRowBearing = 1.1;

// Throws InputError unless 1 <= level <= kMaxChainLevel and level - 1 <= obstacles <= 60.
void CheckChainCounts(int obstacles, int level);

// The scene as a YAML file that LoadScene reads back to the same spec: every key the loader
// reads (objects of every shape, fixtures, the zone's placement, cameras, the physics and render
// options that differ from the defaults), numbers to 6 significant digits.
std::string SceneToYaml(const SceneSpec& scene, const std::string& header_comment);

// The layout with about half its cylinders made household meshes from the folder `assets` (a
// can, a can written as a scan, a bottle: tools/make_meshes.py), loaded and checked as a scene
// file would be; the layout unchanged when none was drawn or the meshes do not fit it.
SceneSpec WithMeshes(const SceneSpec& layout, const std::string& assets, uint64_t seed);

}  // namespace qtree::scene
