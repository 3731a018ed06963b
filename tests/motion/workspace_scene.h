// The workspace benchmark's scene, shared with its tests: a lone 6 cm cylinder at (r, bearing)
// on a table that surrounds the arm, free slots 60 deg to either side at the same radius, the
// target parked behind the arm.
#pragma once

#include <cmath>
#include <string>

#include "scene/scene_spec.h"

namespace qtree::testing {

inline scene::ObjectSpec WorkspaceCylinder(const std::string& name, double x, double y) {
  scene::ObjectSpec o;
  o.name = name;
  o.radius = 0.03;
  o.height = 0.14;
  o.xy = {x, y};
  return o;
}

// `bearing` in rad from the base's x axis; the cylinder is named "C".
inline scene::SceneSpec WorkspaceCell(double r, double bearing) {
  scene::SceneSpec s;
  s.name = "workspace";
  s.table.size = {2.2, 2.2};
  s.table.center = {0.0, 0.0};
  s.table.height = 0.7;
  s.target = WorkspaceCylinder("target", -0.7, 0.0);
  s.target.is_target = true;
  s.target.rgba = {0.15, 0.75, 0.2, 1.0};
  s.target_place = {-0.7, 0.2};
  s.obstacles = {WorkspaceCylinder("C", r * std::cos(bearing), r * std::sin(bearing))};
  for (double side : {-M_PI / 3.0, M_PI / 3.0}) {
    s.zone.slots.push_back({r * std::cos(bearing + side), r * std::sin(bearing + side)});
  }
  return s;
}

}  // namespace qtree::testing
