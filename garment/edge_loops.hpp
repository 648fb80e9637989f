// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The dataset's edge-loop convention: a panel's loop runs counter-clockwise and
// starts at the vertex nearest the low-left corner of the panel's bounding box
// (of its loop vertices). The networks see panels in this form, so patterns
// from other sources are brought into it.
//
//   nt::normalize_edge_loops(pattern);   // panels re-ordered, stitches follow

#include "garment/pattern.hpp"

#include <vector>

namespace nt {

// Re-orders one panel's loop; vertices keep their indices. A clockwise loop
// (negative signed area, curves included) is reversed: edge order flips, each
// edge's endpoints swap and its curvature (cx, cy) becomes (1 - cx, -cy), which
// keeps the control point. Then the loop is rotated to start at the vertex
// nearest the low-left corner (the first of equals in loop order, so
// normalizing twice changes nothing). Returns, for each old edge index, its new
// index. Throws nt::PatternError if an edge refers to a missing vertex.
std::vector<int> normalize_edge_loop(Panel& panel);

// True when normalize_edge_loop would leave the panel as it is.
bool edge_loop_is_normalized(const Panel& panel);

// All panels, with every stitch's edge indices remapped to match.
void normalize_edge_loops(Pattern& pattern);

}  // namespace nt
