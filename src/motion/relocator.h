// Relocating one object: side grasp, OMPL Cartesian paths, STPIK check, then execution in
// MuJoCo driven by the STPIK controller, validated by contacts.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "motion/relocation.h"
#include "motion/stages.h"
#include "scene/scene_spec.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"

namespace qtree::motion {

// Relocates objects of a scene in a world whose arm is at home.
class Relocator {
 public:
  Relocator(const scene::SceneSpec& scene, RelocationOptions options);

  // Moves `object` to the first of `destinations` (x, y on the table) that some approach can
  // reach, trying them in order for each approach. On success the world is left in the state
  // after the move (arm back at home); on failure it is restored to where it was. `settled`
  // objects (already relocated) are not to be moved again: no blocker set names them.
  Relocation Relocate(sim::World& world, const std::string& object,
                      const std::vector<std::array<double, 2>>& destinations,
                      const std::set<std::string>& settled = {}) const;
  Relocation Relocate(sim::World& world, const std::string& object,
                      const std::array<double, 2>& destination) const {
    return Relocate(world, object, std::vector<std::array<double, 2>>{destination});
  }

  const RelocationOptions& options() const { return options_; }

 private:
  scene::SceneSpec scene_;
  RelocationOptions options_;
  // the arm's kinematics for the last world relocated in (its mjData is costly to make anew)
  mutable std::shared_ptr<sim::ArmKinematics> kin_;
  mutable uint64_t kin_world_ = 0;
};

// Free space kept between an object set down in a slot and any other object's footprint (m).
constexpr double kSlotGap = 0.03;

// Where `object` may go in the world's present state: p_t,f for the target; else the relocation
// slots that no other object stands on (footprints kSlotGap apart), in the scene's order, or
// with `placement: keep_ways` those that close the fewest ways first: a slot closes the way of
// an object still where the scene put it (not in `moved`, the target among them) when the
// object's footprint there crosses a strip the hand comes in by at one of that object's grasp
// headings (as long as the pre-grasp standoff and the hand, as wide as the hand).
std::vector<std::array<double, 2>> FreeDestinations(const sim::World& world, const scene::SceneSpec& scene,
                                                    const std::string& object,
                                                    const std::set<std::string>& moved = {});

// Where every object of a scene is, by name.
std::map<std::string, std::array<double, 3>> ObjectPositions(const sim::World& world,
                                                             const scene::SceneSpec& scene);

// The verdict on a relocation from the physics state it left: every other object moved less
// than `others_tolerance`, `object` was lifted (its peak height `peak_z` at least `lift_min`
// above its start), stands within `place_tolerance` of `destination` and upright. Returns ""
// when all hold, else the reason ("disturbed_others", "grasp_slipped", "misplaced") with a
// sentence in *detail.
RelocationStatus JudgeOutcome(const sim::World& world, const std::string& object,
                         const std::map<std::string, std::array<double, 3>>& start,
                         double peak_z, const std::array<double, 2>& destination,
                         const RelocationOptions& options, std::string* detail);

}  // namespace qtree::motion
