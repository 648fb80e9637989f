// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Drawing a panel in a design frame and placing it around the body. A
// component draws each panel's outline edge by edge (straight, or a quadratic
// Bezier through an absolute control point), names the edges it will stitch,
// then puts the drawing into the world with a Frame.
//
//   Outline o({-20, 0});
//   o.line_to({20, 0}, "hem").line_to({18, 40}, "side_left").line_to({-18, 40}, "top");
//   o.close_line("side_right");
//   NamedPanel front = make_panel("skirt_front", o);
//   place(front, Frame{{0, 108, 16}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "garment/pattern.hpp"

namespace nt::synth {

class Outline {
 public:
  explicit Outline(const Eigen::Vector2d& start) : points_{start} {}
  Outline& line_to(const Eigen::Vector2d& point, const std::string& edge_name);
  Outline& curve_to(const Eigen::Vector2d& point, const Eigen::Vector2d& control, const std::string& edge_name);
  // The last edge, back to the start.
  Outline& close_line(const std::string& edge_name);
  Outline& close_curve(const Eigen::Vector2d& control, const std::string& edge_name);

  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  const std::vector<std::optional<Eigen::Vector2d>>& controls() const { return controls_; }
  const std::vector<std::string>& edge_names() const { return names_; }
  bool closed() const { return closed_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<std::optional<Eigen::Vector2d>> controls_;  // per edge
  std::vector<std::string> names_;
  bool closed_ = false;
};

// A panel and the names of its edges (edge name -> index in panel.edges).
struct NamedPanel {
  Panel panel;
  std::map<std::string, int> edges;
  int edge(const std::string& name) const;  // DesignError if unknown
};

// Vertices in outline order; edge i runs from point i to point i + 1. The
// panel's class is its name. DesignError if the outline is not closed.
NamedPanel make_panel(const std::string& name, const Outline& outline);

// Where a design frame lies in the world: the design point (x, y) goes to
// origin + x * u + y * v; `normal` is the side of the panel facing away from the
// body. u, v, normal orthonormal. When u x v = -normal the drawing is mirrored
// (x -> -x) so that the placement stays a rotation.
struct Frame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};
void place(NamedPanel& panel, const Frame& frame);

// The panel mirrored across the body's sagittal plane (world X -> -X): the
// counterpart on the other side, same edge names, given name and class.
NamedPanel mirrored_left_right(const NamedPanel& panel, const std::string& name);

// Moves the panel's vertices so that their bounding box starts at (0, 0), and
// its translation so that nothing moves in the world.
void move_origin_to_corner(Panel& panel);

// The relative curvature cy (with cx = 0.5, bulging to the left of start -> end
// for cy > 0, to the right for sign < 0) that makes the quadratic Bezier from
// `start` to `end` exactly `length_cm` long. DesignError when the chord is not
// shorter than the length.
double curvature_for_length(const Eigen::Vector2d& start, const Eigen::Vector2d& end, double length_cm, double sign,
                            const std::string& what);

// The absolute control point that makes the quadratic Bezier from start to end
// pass through `through` at parameter t (0 < t < 1).
Eigen::Vector2d control_through(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                const Eigen::Vector2d& through, double t);

// Perimeter of the ellipse of a body cross-section of the given full width and
// depth (Ramanujan's approximation), cm.
double girth(double width_cm, double depth_cm);

}  // namespace nt::synth
