// Bar charts with a small pixel font.
#include "cli/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace qtree::cli {

namespace {

// 3x5 glyphs, rows top to bottom, '#' set.
const std::map<char, const char*>& Font() {
  static const std::map<char, const char*> font = {
      {'0', "###" "#.#" "#.#" "#.#" "###"}, {'1', ".#." "##." ".#." ".#." "###"},
      {'2', "###" "..#" "###" "#.." "###"}, {'3', "###" "..#" "###" "..#" "###"},
      {'4', "#.#" "#.#" "###" "..#" "..#"}, {'5', "###" "#.." "###" "..#" "###"},
      {'6', "###" "#.." "###" "#.#" "###"}, {'7', "###" "..#" "..#" "..#" "..#"},
      {'8', "###" "#.#" "###" "#.#" "###"}, {'9', "###" "#.#" "###" "..#" "###"},
      {'.', "..." "..." "..." "..." ".#."}, {'*', "#.#" ".#." "#.#" "..." "..."},
      {'-', "..." "..." "###" "..." "..."}, {' ', "..." "..." "..." "..." "..."},
      {'a', "###" "#.#" "###" "#.#" "#.#"}, {'c', "###" "#.." "#.." "#.." "###"},
      {'d', "##." "#.#" "#.#" "#.#" "##."}, {'e', "###" "#.." "###" "#.." "###"},
      {'g', "###" "#.." "#.#" "#.#" "###"}, {'h', "#.#" "#.#" "###" "#.#" "#.#"},
      {'i', "###" ".#." ".#." ".#." "###"}, {'l', "#.." "#.." "#.." "#.." "###"},
      {'n', "##." "#.#" "#.#" "#.#" "#.#"}, {'o', "###" "#.#" "#.#" "#.#" "###"},
      {'p', "###" "#.#" "###" "#.." "#.."}, {'r', "##." "#.#" "##." "#.#" "#.#"},
      {'s', "###" "#.." "###" "..#" "###"}, {'t', "###" ".#." ".#." ".#." ".#."},
      {'u', "#.#" "#.#" "#.#" "#.#" "###"}, {'v', "#.#" "#.#" "#.#" "#.#" ".#."},
      {'f', "###" "#.." "###" "#.." "#.."}, {'m', "###" "###" "#.#" "#.#" "#.#"},
      {'b', "##." "#.#" "##." "#.#" "##."}, {'k', "#.#" "#.#" "##." "#.#" "#.#"},
      {'y', "#.#" "#.#" "###" ".#." ".#."}, {'(', ".#." "#.." "#.." "#.." ".#."},
      {')', ".#." "..#" "..#" "..#" ".#."}, {'+', "..." ".#." "###" ".#." "..."},
      {'/', "..#" "..#" ".#." "#.." "#.."}, {'=', "..." "###" "..." "###" "..."},
  };
  return font;
}

void Fill(render::Image* im, int x0, int y0, int x1, int y1, const uint8_t rgb[3]) {
  for (int y = std::max(0, y0); y < std::min(im->height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(im->width, x1); ++x) {
      uint8_t* p = &im->rgb[3 * (static_cast<size_t>(y) * im->width + x)];
      p[0] = rgb[0];
      p[1] = rgb[1];
      p[2] = rgb[2];
    }
  }
}

// Text at (x, y) top-left, `scale` pixels per font pixel; returns the width drawn.
int Text(render::Image* im, int x, int y, const std::string& text, int scale, const uint8_t rgb[3]) {
  int cx = x;
  for (char raw : text) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(raw)));
    auto it = Font().find(c);
    const char* g = it != Font().end() ? it->second : Font().at(' ');
    for (int row = 0; row < 5; ++row) {
      for (int col = 0; col < 3; ++col) {
        if (g[row * 3 + col] == '#') {
          Fill(im, cx + col * scale, y + row * scale, cx + (col + 1) * scale, y + (row + 1) * scale, rgb);
        }
      }
    }
    cx += 4 * scale;
  }
  return cx - x;
}

int TextWidth(const std::string& text, int scale) { return static_cast<int>(text.size()) * 4 * scale; }

}  // namespace

render::Image BarChart(const std::vector<Panel>& panels, int panel_width, int height) {
  render::Image im;
  im.width = panel_width * static_cast<int>(std::max<size_t>(1, panels.size()));
  im.height = height;
  im.rgb.assign(static_cast<size_t>(im.width) * im.height * 3, 255);
  const uint8_t black[3] = {30, 30, 30}, grey[3] = {170, 170, 170};
  const uint8_t colours[4][3] = {{90, 120, 200}, {230, 150, 60}, {90, 170, 90}, {200, 80, 80}};
  for (size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    const int ox = static_cast<int>(p) * panel_width;
    Text(&im, ox + (panel_width - TextWidth(panel.title, 3)) / 2, 8, panel.title, 3, black);
    const int top = 50, bottom = height - 30, left = ox + 20, right = ox + panel_width - 20;
    Fill(&im, left, bottom, right, bottom + 2, black);
    double top_value = 1.0;
    for (const Bar& b : panel.bars) top_value = std::max(top_value, b.mean + b.std);
    const int n = static_cast<int>(panel.bars.size());
    const int slot = n > 0 ? (right - left) / n : 0;
    for (int i = 0; i < n; ++i) {
      const Bar& b = panel.bars[i];
      auto y_of = [&](double v) { return bottom - static_cast<int>((bottom - top) * v / top_value); };
      const int x0 = left + i * slot + slot / 5, x1 = left + (i + 1) * slot - slot / 5;
      Fill(&im, x0, y_of(b.mean), x1, bottom, colours[i % 4]);
      // one standard deviation
      const int xm = (x0 + x1) / 2;
      Fill(&im, xm - 1, y_of(b.mean + b.std), xm + 1, y_of(std::max(0.0, b.mean - b.std)), grey);
      Fill(&im, xm - 6, y_of(b.mean + b.std), xm + 6, y_of(b.mean + b.std) + 2, grey);
      char value[32];
      std::snprintf(value, sizeof value, "%.0f", b.mean);
      Text(&im, xm - TextWidth(value, 2) / 2, std::max(top - 16, y_of(b.mean + b.std) - 14), value, 2, black);
      Text(&im, xm - TextWidth(b.label, 2) / 2, bottom + 8, b.label, 2, black);
    }
  }
  return im;
}

}  // namespace qtree::cli
