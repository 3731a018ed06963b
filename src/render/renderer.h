// Off-screen rendering of a World with OSMesa (no display, no X, no EGL) into RGB images.
#pragma once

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
  Image Render(const sim::World& world, const std::string& camera);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes the image as a PNG file (no timestamp, so the same image gives the same bytes).
// Throws InputError naming the path when it cannot be written.
void WritePng(const Image& image, const std::string& path);

// A contact sheet: images side by side in rows of `columns`, scaled down by `scale` (1, 2, 4).
Image ContactSheet(const std::vector<Image>& images, int columns, int scale);

}  // namespace qtree::render
