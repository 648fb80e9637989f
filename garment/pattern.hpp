// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The sewing-pattern domain model: panels (closed loops of straight and
// quadratic-Bezier edges placed in 3D) and the stitches between their edges.
// Lengths are centimetres; a panel's 3D point is R * [x, y, 0] + T.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace nt {

// An edge from vertex `start` to vertex `end` of its panel. A curved edge is a
// quadratic Bezier whose control point is s + cx * d + cy * perp(d), d = e - s,
// perp(d) = (-d.y, d.x) ("relative" curvature of the dataset).
struct Edge {
  int start = 0;
  int end = 0;
  bool curved = false;
  Eigen::Vector2d curvature = Eigen::Vector2d::Zero();  // (cx, cy), meaningful when curved
};

struct Panel {
  std::string name;
  std::string panel_class;                                 // one of the configured PanelClasses, or empty
  std::vector<Eigen::Vector2d> vertices;                   // panel space, cm
  std::vector<Edge> edges;                                 // ordered closed loop
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // cm, of the panel origin
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();  // Euler XYZ degrees, R = Rz*Ry*Rx
  // Keys of the panel's specification.json object this model does not
  // interpret, as JSON object text (empty = none), so a round trip keeps them.
  std::string extra_json;
};

struct EdgeRef {
  std::string panel;
  int edge = 0;
  bool operator==(const EdgeRef& o) const { return panel == o.panel && edge == o.edge; }
};

struct Stitch {
  EdgeRef a;
  EdgeRef b;
};

struct Pattern {
  std::string name;
  std::vector<Panel> panels;
  std::vector<Stitch> stitches;
  std::vector<std::string> panel_order;  // as read; empty = order of `panels`
  // Fields of specification.json this model does not interpret (e.g. design
  // parameters), kept as JSON text so that a read/write round trip loses nothing.
  std::string extra_json;        // top-level keys other than "pattern" and "properties"
  std::string extra_properties;  // keys of "properties" other than the three we own
  std::string extra_pattern;     // keys of "pattern" other than panels/stitches/panel_order

  const Panel* find(const std::string& panel_name) const;
  Panel* find(const std::string& panel_name);
};

// Exact, member-by-member equality (numbers compared bit for bit, not within a
// tolerance): what a lossless file round trip must preserve.
bool operator==(const Edge& a, const Edge& b);
bool operator==(const Panel& a, const Panel& b);
bool operator==(const Stitch& a, const Stitch& b);
bool operator==(const Pattern& a, const Pattern& b);
inline bool operator!=(const Edge& a, const Edge& b) { return !(a == b); }
inline bool operator!=(const Panel& a, const Panel& b) { return !(a == b); }
inline bool operator!=(const Stitch& a, const Stitch& b) { return !(a == b); }
inline bool operator!=(const Pattern& a, const Pattern& b) { return !(a == b); }

}  // namespace nt
