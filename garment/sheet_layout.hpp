// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Panels laid out flat on one sheet for drawing (SVG, PDF): upright (the
// panel's y up), side by side, not overlapping. Sheet coordinates are cm
// with y down, from the sheet's top-left corner.
//
//   const nt::SheetLayout sheet = nt::lay_out_sheet(pattern, 1.0);
//   for (const auto& piece : sheet.pieces) draw(piece.to_sheet(vertex));

#include "garment/pattern.hpp"

#include <Eigen/Core>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace nt {

struct SheetPiece {
  const Panel* panel = nullptr;  // into the pattern laid out
  Eigen::Vector2d low = Eigen::Vector2d::Zero(), high = Eigen::Vector2d::Zero();  // its box, panel space
  Eigen::Vector2d corner = Eigen::Vector2d::Zero();  // sheet position of the box's top-left corner

  double width() const { return high.x() - low.x(); }
  double height() const { return high.y() - low.y(); }
  // A point of the panel in the box's own frame (y down from its top), and on the sheet.
  Eigen::Vector2d to_box(const Eigen::Vector2d& p) const { return {p.x() - low.x(), high.y() - p.y()}; }
  Eigen::Vector2d to_sheet(const Eigen::Vector2d& p) const { return corner + to_box(p); }
};

struct SheetLayout {
  std::vector<SheetPiece> pieces;  // tallest first
  double width = 0, height = 0;    // cm, margins included
};

// The stitch of each stitched edge, by (panel name, edge index): what the
// drawings number the edges of one seam with.
std::map<std::pair<std::string, int>, int> stitch_of_edges(const Pattern& pattern);

// Where a stitched edge's number is written: `inset_cm` inside the panel
// from the middle of the edge (panel space).
Eigen::Vector2d stitch_label_point(const Panel& panel, int edge, double inset_cm);

// Each panel's box (vertices and control points, grown by `allowance_cm` for
// a cut line outside it) with `margin_cm` of free space around it, in rows
// (shelf packing, tallest first) `row_width_cm` wide, or, when that is 0,
// about 1.5x as wide as a square of the same area. A box wider than the row
// has a row of its own.
SheetLayout lay_out_sheet(const Pattern& pattern, double allowance_cm, double margin_cm = 3.0,
                          double row_width_cm = 0);

}  // namespace nt
