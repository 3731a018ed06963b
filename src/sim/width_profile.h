// How wide an object is across a horizontal direction, band by band up its height: what the
// fingers of a side grasp closing along that direction would have to span.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "sim/world.h"

namespace qtree::sim {

struct WidthBand {
  double z0 = 0.0, z1 = 0.0;  // world heights of the band (m)
  double width = 0.0;         // extent of the object's cross-section along `across` (m)
  double lo = 0.0, hi = 0.0;  // that extent's ends, as world positions projected on `across` (m)
};

// The body's geoms where the world has them now, in `bands` equal bands of its height: a mesh by
// its hull (its vertices in the band and where its edges cross the band's planes), a cylinder
// or sphere by its diameter, a box by its footprint's extent. `across` is a horizontal unit
// vector. Empty for an unknown body.
std::vector<WidthBand> WidthProfile(const World& world, const std::string& body, const Eigen::Vector2d& across,
                                    int bands = 12);

}  // namespace qtree::sim
