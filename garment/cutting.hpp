// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A pattern as the cutting table needs it: each panel's outline as a closed
// polyline within a chord tolerance (the sew line), the cut line offset
// outward from it by the seam allowance, notches where pieces must meet, and
// a grain line. Panel space, centimetres. The SVG, DXF and PDF writers draw
// the same pieces.
//
//   nt::CuttingOptions options;
//   options.seam_allowance_cm = 1.5;
//   for (const nt::CuttingPiece& piece : nt::cutting_pieces(pattern, options)) ...

#include "garment/pattern.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace nt {

struct CuttingOptions {
  double seam_allowance_cm = 1.0;    // stitched edges; 0 cuts on the sew line
  double hem_allowance_cm = 1.0;     // edges of no stitch: hems, openings
  double chord_tolerance_cm = 0.01;  // curves as polylines: farthest any chord lies from its curve
  double notch_depth_cm = 0.6;
  double long_edge_cm = 15.0;  // a stitched edge longer than this is notched at its middle too
  bool notches = true;
};

// A point of an outline: a turn point (a corner of the panel, where an edge
// starts) or a curve point (one between, where a curve was flattened).
struct OutlinePoint {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  bool turn = false;
};

// A slit notch: it starts on the cut line at `at` and runs `inward` (a unit
// vector into the piece) for the notch depth.
struct Notch {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  Eigen::Vector2d inward = Eigen::Vector2d::Zero();
  int edge = 0;  // the panel's edge it marks
};

struct CuttingPiece {
  std::string name;
  std::vector<OutlinePoint> sew_line;  // closed (the last point joins the first), counter-clockwise
  std::vector<OutlinePoint> cut_line;  // closed; the sew line itself when both allowances are 0
  std::vector<Notch> notches;          // at both ends of every stitched edge, and the middle of long ones
  Eigen::Vector2d grain_start = Eigen::Vector2d::Zero(), grain_end = Eigen::Vector2d::Zero();  // along +y
};

// One piece per panel, in the pattern's panel order. Throws
// std::invalid_argument naming the panel when its edges do not form a closed
// loop, and for options out of range (negative widths, a tolerance <= 0).
std::vector<CuttingPiece> cutting_pieces(const Pattern& pattern, const CuttingOptions& options = {});

// Length of the closed polyline, and the largest and smallest distance from
// the points of `from` to the segments of `to` (for checks and tests).
double outline_length(const std::vector<OutlinePoint>& outline);
double farthest_distance(const std::vector<OutlinePoint>& from, const std::vector<OutlinePoint>& to);
double nearest_distance(const std::vector<OutlinePoint>& from, const std::vector<OutlinePoint>& to);

}  // namespace nt
