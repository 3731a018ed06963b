#include "render/image.h"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "common/error.h"

namespace qtree::render {

void WritePng(const Image& image, const std::string& path, int level) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw InputError({InputProblem{path, 0, 0, "cannot write file"}});
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    std::remove(path.c_str());
    throw InputError({InputProblem{path, 0, 0, "cannot encode PNG"}});
  }
  png_init_io(png, f);
  png_set_compression_level(png, std::clamp(level, 1, 9));
  // at the fast levels no filter instead of trying all five on every row: a rendered frame's
  // flat and checkered regions deflate best as they are (about 10 % smaller and 20 % faster
  // than the sub filter on the main job's frames)
  if (level <= 2) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.At(0, y)));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) {
    std::remove(path.c_str());
    throw InputError({InputProblem{path, 0, 0, "cannot write file"}});
  }
}

Image ContactSheet(const std::vector<Image>& images, int columns, int scale) {
  Image sheet;
  if (images.empty()) return sheet;
  const int w = images[0].width / scale, h = images[0].height / scale;
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  const int cols = std::min(columns, static_cast<int>(images.size()));
  sheet.width = cols * w;
  sheet.height = rows * h;
  sheet.rgb.assign(static_cast<size_t>(sheet.width) * sheet.height * 3, 255);
  for (size_t i = 0; i < images.size(); ++i) {
    const int ox = static_cast<int>(i % columns) * w, oy = static_cast<int>(i / columns) * h;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        // box filter over the scale x scale block
        int sum[3] = {0, 0, 0};
        for (int dy = 0; dy < scale; ++dy) {
          for (int dx = 0; dx < scale; ++dx) {
            const uint8_t* p = images[i].At(x * scale + dx, y * scale + dy);
            for (int c = 0; c < 3; ++c) sum[c] += p[c];
          }
        }
        uint8_t* q = &sheet.rgb[3 * (static_cast<size_t>(oy + y) * sheet.width + ox + x)];
        for (int c = 0; c < 3; ++c) q[c] = static_cast<uint8_t>(sum[c] / (scale * scale));
      }
    }
  }
  return sheet;
}

}  // namespace qtree::render
