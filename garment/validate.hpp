// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The rules a sewing pattern must follow before anything is computed from it.
// Each problem is one line that starts with its location in specification.json
// terms, e.g. "pattern.panels.front.edges[2]: starts at vertex 3, but edges[1]
// ends at vertex 2 (the loop is not closed)".
//
// Rules:
// - a panel has a unique, non-empty name and at least one vertex;
// - its edges form one closed loop: edge i ends where edge i+1 starts, the last
//   ends where the first starts;
// - a loop of straight edges needs 3 edges; with a curved edge 2 are enough
//   (a straight edge and a curve enclose an area), 1 never is;
// - every edge joins two different, existing vertices at different positions;
// - vertices, curvatures, translations and rotations are finite numbers;
// - at most one panel per panel class;
// - stitches name existing panels and edges, never join an edge with itself,
//   and an edge is in at most one stitch;
// - panel_order, when given, lists every panel exactly once.

#include "garment/pattern.hpp"

#include <string>
#include <vector>

namespace nt {

std::vector<std::string> validation_problems(const Pattern& pattern);

// Throws nt::PatternError "<source>: <problem>" or, for several,
// "<source>: N problems:" followed by one indented line per problem.
void validate(const Pattern& pattern, const std::string& source);

}  // namespace nt
