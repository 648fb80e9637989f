// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Panel-space geometry of edges: control points, points along an edge, edge
// lengths and the area enclosed by a panel's loop. Lengths in cm.
//
//   const nt::Panel& front = *pattern.find("front");
//   double hem_cm = nt::edge_length(front, 0);
//   auto outline = nt::sample_edge(front, 0, 20);   // 20 points, both ends included

#include "garment/pattern.hpp"

#include <Eigen/Core>
#include <vector>

namespace nt {

// Control point of the quadratic Bezier from `start` to `end` with relative
// curvature (cx, cy): start + cx * d + cy * perp(d), d = end - start, perp(d) = (-d.y, d.x).
Eigen::Vector2d control_point(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                              const Eigen::Vector2d& curvature);
// The inverse: relative curvature of an absolute control point. Needs start != end.
Eigen::Vector2d relative_curvature(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                   const Eigen::Vector2d& control);

// Absolute control point of `panel.edges[edge]`; a straight edge gives its midpoint
// (the control point of a straight quadratic Bezier).
Eigen::Vector2d control_point(const Panel& panel, int edge);

// Point at parameter t in [0, 1] along the edge (a straight edge is linear in t).
Eigen::Vector2d edge_point(const Panel& panel, int edge, double t);

// The edge's derivative d/dt at parameter t in [0, 1] (its direction of travel there).
Eigen::Vector2d edge_tangent(const Panel& panel, int edge, double t);

// n >= 2 points at evenly spaced parameters t = i / (n - 1), both endpoints included.
std::vector<Eigen::Vector2d> sample_edge(const Panel& panel, int edge, int n);

// Arc length of the edge, cm, to 1e-9 relative (adaptive Gauss-Legendre quadrature).
double edge_length(const Panel& panel, int edge);

// Area enclosed by the panel's edge loop, curves included; positive when the
// loop runs counter-clockwise. Assumes a closed loop.
double signed_area(const Panel& panel);

// Whether the panel's outline, each edge sampled at `samples_per_edge` points
// (curves as polylines), crosses or touches itself (Boost.Geometry's
// self-intersection test): such a panel cannot be cut or meshed.
bool outline_crosses_itself(const Panel& panel, int samples_per_edge = 8);

// Splits the edge in two at its middle parameter (t = 0.5; a curve by de
// Casteljau, so the two halves trace the same curve): a new vertex after the
// edge's start in the vertex list, the second half after the first in the
// edge list. Later edges' indices grow by one; stitches that name the panel's
// edges are the caller's to renumber.
void split_edge(Panel& panel, int edge);

// The reverse: joins the edge and the next one in the loop (edge n - 1 and
// edge 0 for the last) into one edge through the vertex between them, which
// is removed. The joined edge runs from the first's start to the second's
// end, straight where both are straight and in line, otherwise the quadratic
// Bezier that passes through the removed vertex at its middle (t = 0.5). It
// takes the first's index (0 for the last edge and edge 0); later edges'
// indices fall by one. Needs at least 4 edges and the two ends apart.
void merge_edges(Panel& panel, int edge);

}  // namespace nt
