// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Line charts as SVG, the one plotter of the project (training loss curves,
// the robustness sweep): a title, labelled axes with grid lines, one
// polyline per series and a legend.
//
//   nt::Chart c;
//   c.title = "loss per epoch";
//   c.log_y = true;
//   c.series.push_back({"train", "#1f77b4", {{0.5, 1.2}, {1.5, 0.8}}});
//   std::string svg = nt::charts_svg({c}, 640, 400);

#include <string>
#include <utility>
#include <vector>

namespace nt {

struct ChartSeries {
  std::string name, colour;
  std::vector<std::pair<double, double>> points;  // (x, y); non-finite ones, and y <= 0 on a log axis, are left out
};

struct Chart {
  std::string title, x_label;
  bool log_y = false;           // decades, grid lines at powers of ten
  double x_max = 0;             // the right end of the x axis (0: the data's largest x); it starts at 0
  double y_max = 0;             // linear axes: the top (0: 1.1 x the data's largest y, rounded up); they start at 0
  std::vector<double> x_ticks;  // x values labelled under the axis
  std::vector<ChartSeries> series;
};

// The charts side by side, each `width` x `height` pixels, as one SVG document.
std::string charts_svg(const std::vector<Chart>& charts, double width, double height);

}  // namespace nt
