// SPDX-License-Identifier: BSD-3-Clause
#include "garment/sheet_layout.hpp"

#include "garment/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace nt {

std::map<std::pair<std::string, int>, int> stitch_of_edges(const Pattern& pattern) {
  std::map<std::pair<std::string, int>, int> out;
  for (std::size_t k = 0; k < pattern.stitches.size(); ++k) {
    const Stitch& s = pattern.stitches[k];
    out.emplace(std::make_pair(s.a.panel, s.a.edge), static_cast<int>(k));
    out.emplace(std::make_pair(s.b.panel, s.b.edge), static_cast<int>(k));
  }
  return out;
}

Eigen::Vector2d stitch_label_point(const Panel& panel, int edge, double inset_cm) {
  const Edge& e = panel.edges[size_t(edge)];
  const Eigen::Vector2d d = panel.vertices[size_t(e.end)] - panel.vertices[size_t(e.start)];
  const Eigen::Vector2d normal = d.norm() > 0 ? Eigen::Vector2d(-d.y(), d.x()).normalized() : Eigen::Vector2d::Zero();
  const double inward = signed_area(panel) < 0 ? -1.0 : 1.0;  // the left of a counter-clockwise loop
  return edge_point(panel, edge, 0.5) + inward * inset_cm * normal;
}

SheetLayout lay_out_sheet(const Pattern& pattern, double allowance_cm, double margin_cm, double row_width_cm) {
  SheetLayout layout;
  std::vector<SheetPiece> items;
  double area = 0, widest = 0;
  for (const Panel& panel : pattern.panels) {
    SheetPiece item;
    item.panel = &panel;
    // Vertices and control points: a quadratic Bezier lies inside their hull.
    if (!panel.vertices.empty()) {
      item.low = item.high = panel.vertices.front();
      auto grow = [&](const Eigen::Vector2d& p) {
        item.low = item.low.cwiseMin(p);
        item.high = item.high.cwiseMax(p);
      };
      for (const Eigen::Vector2d& v : panel.vertices) grow(v);
      for (int e = 0; e < static_cast<int>(panel.edges.size()); ++e)
        if (panel.edges[size_t(e)].curved) grow(control_point(panel, e));
      item.low.array() -= allowance_cm;
      item.high.array() += allowance_cm;
    }
    area += (item.width() + 2 * margin_cm) * (item.height() + 2 * margin_cm);
    widest = std::max(widest, item.width() + 2 * margin_cm);
    items.push_back(item);
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const SheetPiece& a, const SheetPiece& b) { return a.height() > b.height(); });
  const double row_width = row_width_cm > 0 ? row_width_cm : std::max(widest, 1.5 * std::sqrt(area));
  double x = 0, row_top = 0, row_height = 0;
  for (SheetPiece& item : items) {
    const double cell_w = item.width() + 2 * margin_cm, cell_h = item.height() + 2 * margin_cm;
    if (x > 0 && x + cell_w > row_width) {
      row_top += row_height;
      x = 0;
      row_height = 0;
    }
    item.corner = {x + margin_cm, row_top + margin_cm};
    x += cell_w;
    row_height = std::max(row_height, cell_h);
    layout.width = std::max(layout.width, x);
  }
  layout.height = row_top + row_height;
  layout.pieces = std::move(items);
  return layout;
}

}  // namespace nt
