// SPDX-License-Identifier: BSD-3-Clause
#include "synth/design_panel.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "garment/geometry.hpp"
#include "garment/placement.hpp"
#include "synth/design.hpp"

namespace nt::synth {

Outline& Outline::line_to(const Eigen::Vector2d& point, const std::string& edge_name) {
  points_.push_back(point);
  controls_.emplace_back(std::nullopt);
  names_.push_back(edge_name);
  return *this;
}

Outline& Outline::curve_to(const Eigen::Vector2d& point, const Eigen::Vector2d& control, const std::string& edge_name) {
  points_.push_back(point);
  controls_.emplace_back(control);
  names_.push_back(edge_name);
  return *this;
}

Outline& Outline::close_line(const std::string& edge_name) {
  controls_.emplace_back(std::nullopt);
  names_.push_back(edge_name);
  closed_ = true;
  return *this;
}

Outline& Outline::close_curve(const Eigen::Vector2d& control, const std::string& edge_name) {
  controls_.emplace_back(control);
  names_.push_back(edge_name);
  closed_ = true;
  return *this;
}

int NamedPanel::edge(const std::string& name) const {
  auto it = edges.find(name);
  if (it == edges.end()) throw DesignError("panel '" + panel.name + "' has no edge named '" + name + "'");
  return it->second;
}

NamedPanel make_panel(const std::string& name, const Outline& outline) {
  if (!outline.closed()) throw DesignError("panel '" + name + "': outline is not closed");
  NamedPanel out;
  out.panel.name = name;
  out.panel.panel_class = name;
  out.panel.vertices = outline.points();
  const int n = static_cast<int>(outline.points().size());
  for (int i = 0; i < n; ++i) {
    Edge e;
    e.start = i;
    e.end = (i + 1) % n;
    if (const auto& c = outline.controls()[i]) {
      e.curved = true;
      e.curvature = relative_curvature(out.panel.vertices[e.start], out.panel.vertices[e.end], *c);
    }
    out.panel.edges.push_back(e);
    if (!out.edges.emplace(outline.edge_names()[i], i).second)
      throw DesignError("panel '" + name + "': two edges named '" + outline.edge_names()[i] + "'");
  }
  return out;
}

namespace {

// x -> -x in panel space. A reflection reverses perp(d), hence cy -> -cy.
void mirror_drawing(Panel& panel) {
  for (auto& v : panel.vertices) v.x() = -v.x();
  for (auto& e : panel.edges)
    if (e.curved) e.curvature.y() = -e.curvature.y();
}

}  // namespace

void place(NamedPanel& named, const Frame& frame) {
  Eigen::Matrix3d r;
  if (frame.u.cross(frame.v).dot(frame.normal) > 0) {
    r << frame.u, frame.v, frame.normal;
  } else {
    mirror_drawing(named.panel);
    r << -frame.u, frame.v, frame.normal;
  }
  named.panel.rotation_deg = euler_deg_from_rotation(r);
  named.panel.translation = frame.origin;
}

NamedPanel mirrored_left_right(const NamedPanel& named, const std::string& name) {
  NamedPanel out = named;
  out.panel.name = name;
  out.panel.panel_class = name;
  mirror_drawing(out.panel);
  const Eigen::Matrix3d m = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  out.panel.rotation_deg = euler_deg_from_rotation(m * panel_rotation(named.panel) * m);
  out.panel.translation = m * named.panel.translation;
  return out;
}

void move_origin_to_corner(Panel& panel) {
  Eigen::Vector2d low = panel.vertices.front();
  for (const auto& v : panel.vertices) low = low.cwiseMin(v);
  panel.translation = to_world(panel, low);
  for (auto& v : panel.vertices) v -= low;
}

double curvature_for_length(const Eigen::Vector2d& start, const Eigen::Vector2d& end, double length_cm, double sign,
                            const std::string& what) {
  const double chord = (end - start).norm();
  if (!(chord < length_cm))
    throw DesignError(what + ": a curve of " + std::to_string(length_cm) + " cm cannot span a chord of " +
                      std::to_string(chord) + " cm");
  Panel probe;
  probe.vertices = {start, end, start + Eigen::Vector2d(0, 0)};
  probe.edges = {Edge{0, 1, true, {0.5, 0}}};
  auto length_at = [&](double cy) {
    probe.edges[0].curvature = {0.5, sign * cy};
    return edge_length(probe, 0);
  };
  double lo = 0, hi = 0.25;
  while (length_at(hi) < length_cm) hi *= 2;
  // Bisection: the length grows monotonically with |cy| at cx = 0.5.
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (length_at(mid) < length_cm ? lo : hi) = mid;
  }
  return sign * 0.5 * (lo + hi);
}

Eigen::Vector2d control_through(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                const Eigen::Vector2d& through, double t) {
  const double a = (1 - t) * (1 - t), b = 2 * (1 - t) * t, c = t * t;
  return (through - a * start - c * end) / b;
}

double girth(double width_cm, double depth_cm) {
  const double a = width_cm / 2, b = depth_cm / 2;
  return M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

}  // namespace nt::synth
