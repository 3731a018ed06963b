// Settling a scene: let physics run with the arm holding home and report how objects rest.
#pragma once

#include <string>
#include <vector>

#include "sim/world.h"

namespace qtree::sim {

// How one object came to rest.
struct RestingObject {
  std::string name;
  double distance_from_base = 0.0;  // horizontal distance of its axis from the arm base (m)
  double moved = 0.0;               // displacement of its centre during settling (m)
  double tilt = 0.0;                // tilt of its axis from vertical after settling (rad)
  std::vector<std::string> touching;  // bodies it touches at the end ("world" = table)
};

// The outcome of settling.
struct SettleReport {
  double seconds = 0.0;
  std::vector<RestingObject> objects;  // target first, then obstacles
  std::vector<Contact> arm_contacts;   // contacts involving the arm (should be none)
};

// Runs the world from home for `seconds` and reports every object of the scene.
SettleReport Settle(World& world, const scene::SceneSpec& scene, double seconds);


}  // namespace qtree::sim
