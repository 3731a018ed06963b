// Off-screen rendering of a World with OSMesa (no display, no X, no EGL) into RGB images.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/world.h"

namespace qtree::render {

// Thrown when rendering cannot start (no OSMesa, size beyond the model's off-screen buffer).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An 8-bit RGB image, top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3

  // The pixel at column x, row y (row 0 at the top).
  const uint8_t* At(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// What is drawn over a scene: bodies tinted and labelled, polylines, a caption.
struct Decorations {
  struct Highlight {
    std::string body;
    std::array<float, 4> rgba = {1, 1, 1, 1};  // the body's geoms take this colour
    float emission = 0.3f;
    std::string label;  // drawn at the body ("" none)
  };
  struct Polyline {
    std::vector<std::array<double, 3>> points;
    std::array<float, 4> rgba = {1, 0, 0, 1};
    double width = 0.006;  // m
    std::string label;     // drawn at the first point
  };
  std::vector<Highlight> highlights;
  std::vector<Polyline> lines;
  std::string caption;  // top left, MuJoCo's overlay font; '\n' breaks lines
  std::string caption_right;  // its second column
};

// A view from above: looking straight down at `center` from `height` metres.
struct TopView {
  std::array<double, 3> center = {0, 0, 0};
  double height = 2.0;
};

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

// Owns the OSMesa context and MuJoCo's visualisation and rendering contexts (RAII).
class OffscreenRenderer {
 public:
  // For `world`'s model at width x height pixels; the size must fit the model's off-screen
  // buffer (<visual><global offwidth offheight>, composed from the scene's render size).
  OffscreenRenderer(const sim::World& world, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders the world's current state from the named camera ("" = the model's first camera,
  // or a free camera framing the model when it has none). Throws RenderError for an unknown
  // camera name.
  Image Render(const sim::World& world, const std::string& camera, const Decorations& decorations = {});
  // Shadows on (the default) or off: a frame without them costs about half as much.
  void set_shadows(bool on);

  // Renders the world's current state from a free camera.
  Image Render(const sim::World& world, const FreeView& view, const Decorations& decorations = {});

  // Renders the world's current state seen from above.
  Image RenderFromAbove(const sim::World& world, const TopView& view, const Decorations& decorations = {});

 private:
  Image Draw(const sim::World& world, mjvCamera* camera, const Decorations& decorations);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes the image as a PNG file (no timestamp, so the same image gives the same bytes) at a
// zlib level (1 fastest .. 9 smallest). Throws InputError naming the path when it cannot be
// written.
void WritePng(const Image& image, const std::string& path, int level = 6);

// A contact sheet: images side by side in rows of `columns`, scaled down by `scale` (1, 2, 4).
Image ContactSheet(const std::vector<Image>& images, int columns, int scale);

}  // namespace qtree::render
