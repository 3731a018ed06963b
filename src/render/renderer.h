// Off-screen rendering of a World with OSMesa (no display, no X, no EGL) into RGB images.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "sim/world.h"

namespace qtree::render {

// Thrown when rendering cannot start (no OSMesa, size beyond the model's off-screen buffer).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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

// Owns the OSMesa context and MuJoCo's visualisation and rendering contexts (RAII).
// Starts the GL driver on the calling thread, if nothing in the process has drawn yet: the
// driver's own threads, which it keeps for the process's life, take that thread's scheduling
// priority. Called before drawing on a thread that runs at a lower priority, so that the host
// process is not left with low-priority driver threads.
void StartDriver();

class OffscreenRenderer {
 public:
  // For `world`'s model at width x height pixels; the size must fit the model's off-screen
  // buffer (<visual><global offwidth offheight>, composed from the scene's render size).
  // `draft`: curved surfaces drawn with 16 slices and 8 stacks instead of the model's quality
  // (MuJoCo's 28 and 16 by default), half the triangles, and textures sampled without their
  // smaller levels: for the many frames of a move, where a cylinder spans a few dozen pixels
  // and the two look the same.
  OffscreenRenderer(const sim::World& world, int width, int height, bool draft = false);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders the world's current state from the named camera ("" = the model's first camera,
  // or a free camera framing the model when it has none). Throws RenderError for an unknown
  // camera name.
  Image Render(const sim::World& world, const std::string& camera, const Decorations& decorations = {});
  // Shadows on (the default) or off: a frame without them costs about half as much.
  void set_shadows(bool on);
  // The floor's reflection on (the default) or off (it draws the scene a second time).
  void set_reflections(bool on);

  // Renders the world's current state from a free camera.
  Image Render(const sim::World& world, const FreeView& view, const Decorations& decorations = {});

  // Renders the world's current state seen from above.
  Image RenderFromAbove(const sim::World& world, const TopView& view, const Decorations& decorations = {});

 private:
  Image Draw(const sim::World& world, mjvCamera* camera, const Decorations& decorations);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace qtree::render
