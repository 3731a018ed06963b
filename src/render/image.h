// RGB images: PNG files and contact sheets (no GL: the off-screen renderer and the viewer share it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace qtree::render {

// An 8-bit RGB image, top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3

  // The pixel at column x, row y (row 0 at the top).
  const uint8_t* At(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// Writes the image as a PNG file (no timestamp, so the same image gives the same bytes) at a
// zlib level (1 fastest .. 9 smallest). Throws InputError naming the path when it cannot be
// written.
void WritePng(const Image& image, const std::string& path, int level = 6);

// A contact sheet: images side by side in rows of `columns`, scaled down by `scale` (1, 2, 4).
Image ContactSheet(const std::vector<Image>& images, int columns, int scale);

}  // namespace qtree::render
