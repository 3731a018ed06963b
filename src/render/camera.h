// Free cameras framed on points (no GL: shared by the off-screen renderer and the viewer).
#pragma once

#include <array>
#include <vector>

namespace qtree::render {

// A free camera (MuJoCo's convention): it looks at `lookat` from `distance` metres along the
// direction of `azimuth` and `elevation` (degrees; elevation below 0 looks down).
struct FreeView {
  std::array<double, 3> lookat = {0, 0, 0};
  double distance = 2.0;
  double azimuth = -40.0;
  double elevation = -30.0;
};

// The view along (azimuth, elevation) whose picture (vertical field of view fovy degrees,
// width / height = aspect) holds a ball of radius `pad` round every point, with `margin` of the
// half-extents to spare.
FreeView FrameView(const std::vector<std::array<double, 3>>& points, double azimuth, double elevation, double fovy,
                   double aspect, double margin = 0.12, double pad = 0.0);
// The view a fraction t (0..1) of the way from a to b (eased: no jump at either end).
FreeView BlendViews(const FreeView& a, const FreeView& b, double t);
// Where a point falls in a picture of the view: x and y in -1..1 across the width and height
// (y up), and whether it lies in front of the camera.
std::array<double, 2> Project(const FreeView& view, const std::array<double, 3>& point, double fovy, double aspect,
                              bool* in_front = nullptr);

}  // namespace qtree::render
