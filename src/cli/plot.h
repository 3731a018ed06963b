// Bar charts of benchmark results as PNG (the paper's Fig. 4 and 5), drawn without a font
// library: a small built-in pixel font for the labels.
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"

namespace qtree::cli {

// One bar: a label, a mean and a standard deviation.
struct Bar {
  std::string label;
  double mean = 0.0;
  double std = 0.0;
};

// A titled panel of bars.
struct Panel {
  std::string title;
  std::vector<Bar> bars;
};

// Panels side by side, each with bars from zero, error whiskers of one standard deviation and
// the mean written above each bar.
render::Image BarChart(const std::vector<Panel>& panels, int panel_width = 320, int height = 260);

}  // namespace qtree::cli
