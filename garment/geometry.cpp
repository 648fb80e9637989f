// SPDX-License-Identifier: BSD-3-Clause
#include "garment/geometry.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nt {
namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

const Edge& checked_edge(const Panel& panel, int edge) {
  if (edge < 0 || edge >= static_cast<int>(panel.edges.size()))
    throw std::out_of_range("panel '" + panel.name + "': edge " + std::to_string(edge) + " does not exist (panel has " +
                            std::to_string(panel.edges.size()) + " edges)");
  const Edge& e = panel.edges[edge];
  const int n = static_cast<int>(panel.vertices.size());
  if (e.start < 0 || e.start >= n || e.end < 0 || e.end >= n)
    throw std::out_of_range("panel '" + panel.name + "': edge " + std::to_string(edge) +
                            " refers to a vertex that does not exist (panel has " + std::to_string(n) + " vertices)");
  return e;
}

struct Bezier {
  Eigen::Vector2d s, c, e;
  Eigen::Vector2d at(double t) const { return (1 - t) * (1 - t) * s + 2 * (1 - t) * t * c + t * t * e; }
  Eigen::Vector2d tangent(double t) const { return 2 * (1 - t) * (c - s) + 2 * t * (e - c); }
  double speed(double t) const { return tangent(t).norm(); }
};

Bezier bezier_of(const Panel& panel, int edge) {
  const Edge& e = checked_edge(panel, edge);
  return {panel.vertices[e.start], control_point(panel, edge), panel.vertices[e.end]};
}

// 5-point Gauss-Legendre on [a, b]: exact for polynomials up to degree 9.
double gauss_legendre(const Bezier& b, double t0, double t1) {
  static const double x[5] = {0.0, 0.5384693101056831, -0.5384693101056831, 0.9061798459386640, -0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                              0.2369268850561891};
  const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
  double sum = 0;
  for (int i = 0; i < 5; ++i) sum += w[i] * b.speed(mid + half * x[i]);
  return sum * half;
}

// The speed is smooth except near a cusp (control point beyond the chord, where
// the speed touches zero), where the subdivision concentrates. Only the interval
// holding the cusp goes deep, so a fixed per-interval tolerance stays cheap.
double adaptive_length(const Bezier& b, double t0, double t1, double whole, double tolerance, int depth) {
  const double mid = 0.5 * (t0 + t1);
  const double left = gauss_legendre(b, t0, mid), right = gauss_legendre(b, mid, t1);
  if (depth >= 30 || std::abs(left + right - whole) <= tolerance) return left + right;
  return adaptive_length(b, t0, mid, left, tolerance, depth + 1) +
         adaptive_length(b, mid, t1, right, tolerance, depth + 1);
}

}  // namespace

Eigen::Vector2d control_point(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                              const Eigen::Vector2d& curvature) {
  const Eigen::Vector2d d = end - start;
  return start + curvature.x() * d + curvature.y() * perp(d);
}

Eigen::Vector2d relative_curvature(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                   const Eigen::Vector2d& control) {
  const Eigen::Vector2d d = end - start, offset = control - start;
  const double length2 = d.squaredNorm();
  if (length2 == 0) throw std::invalid_argument("relative_curvature: edge has zero length");
  return {offset.dot(d) / length2, offset.dot(perp(d)) / length2};
}

Eigen::Vector2d control_point(const Panel& panel, int edge) {
  const Edge& e = checked_edge(panel, edge);
  const Eigen::Vector2d& s = panel.vertices[e.start];
  const Eigen::Vector2d& t = panel.vertices[e.end];
  if (!e.curved) return 0.5 * (s + t);
  return control_point(s, t, e.curvature);
}

Eigen::Vector2d edge_point(const Panel& panel, int edge, double t) { return bezier_of(panel, edge).at(t); }

std::vector<Eigen::Vector2d> sample_edge(const Panel& panel, int edge, int n) {
  if (n < 2) throw std::invalid_argument("sample_edge: need at least 2 points, got " + std::to_string(n));
  const Bezier b = bezier_of(panel, edge);
  std::vector<Eigen::Vector2d> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) points.push_back(i == n - 1 ? b.e : b.at(static_cast<double>(i) / (n - 1)));
  return points;
}

Eigen::Vector2d edge_tangent(const Panel& panel, int edge, double t) { return bezier_of(panel, edge).tangent(t); }

double edge_length(const Panel& panel, int edge) {
  const Bezier b = bezier_of(panel, edge);
  if (!panel.edges[edge].curved) return (b.e - b.s).norm();
  const double hull = (b.c - b.s).norm() + (b.e - b.c).norm();  // bounds the length from above
  if (hull == 0) return 0;
  return adaptive_length(b, 0, 1, gauss_legendre(b, 0, 1), 1e-13 * hull, 0);
}

double signed_area(const Panel& panel) {
  // Green's theorem per edge: the chord's shoelace term plus, for a quadratic
  // Bezier, the segment between chord and curve = 2/3 of triangle (s, c, e).
  double twice_area = 0;
  for (int i = 0; i < static_cast<int>(panel.edges.size()); ++i) {
    const Edge& e = checked_edge(panel, i);
    const Eigen::Vector2d& s = panel.vertices[e.start];
    const Eigen::Vector2d& t = panel.vertices[e.end];
    twice_area += cross(s, t);
    if (e.curved) twice_area += (2.0 / 3.0) * cross(control_point(panel, i) - s, t - s);
  }
  return 0.5 * twice_area;
}

bool outline_crosses_itself(const Panel& panel, int samples_per_edge) {
  namespace bg = boost::geometry;
  using Point = bg::model::d2::point_xy<double>;
  bg::model::ring<Point, true, true> ring;  // clockwise, closed: orientation does not matter to the test
  for (int e = 0; e < static_cast<int>(panel.edges.size()); ++e) {
    const std::vector<Eigen::Vector2d> samples = sample_edge(panel, e, std::max(samples_per_edge, 2));
    for (size_t k = 0; k + 1 < samples.size(); ++k) ring.push_back({samples[k].x(), samples[k].y()});
  }
  if (ring.size() < 3) return true;
  ring.push_back(ring.front());
  return bg::intersects(ring);
}

void split_edge(Panel& panel, int edge) {
  const Bezier b = bezier_of(panel, edge);
  const Edge old = panel.edges[size_t(edge)];
  const Eigen::Vector2d middle = b.at(0.5);
  const int at = old.start + 1;  // the new vertex's index
  for (Edge& e : panel.edges) {
    if (e.start >= at) ++e.start;
    if (e.end >= at) ++e.end;
  }
  panel.vertices.insert(panel.vertices.begin() + at, middle);
  Edge first = panel.edges[size_t(edge)], second = first;
  first.end = at;
  second.start = at;
  if (old.curved) {
    first.curvature = relative_curvature(b.s, middle, 0.5 * (b.s + b.c));
    second.curvature = relative_curvature(middle, b.e, 0.5 * (b.c + b.e));
  }
  panel.edges[size_t(edge)] = first;
  panel.edges.insert(panel.edges.begin() + edge + 1, second);
}

void merge_edges(Panel& panel, int edge) {
  const int n = static_cast<int>(panel.edges.size());
  checked_edge(panel, edge);
  if (n < 4)
    throw std::invalid_argument("panel '" + panel.name + "': " + std::to_string(n) +
                                " edges, too few to merge two (a panel keeps at least 3)");
  const int next = (edge + 1) % n;
  const Edge& first = checked_edge(panel, edge);
  const Edge& second = checked_edge(panel, next);
  if (first.end != second.start)
    throw std::invalid_argument("panel '" + panel.name + "': edges " + std::to_string(edge) + " and " +
                                std::to_string(next) + " do not meet at a vertex");
  const Eigen::Vector2d s = panel.vertices[first.start], v = panel.vertices[first.end], t = panel.vertices[second.end];
  const double chord = (t - s).norm();
  if (chord < 1e-9)
    throw std::invalid_argument("panel '" + panel.name + "': edges " + std::to_string(edge) + " and " +
                                std::to_string(next) + " start and end at one point; merged they would close on it");
  Edge merged{first.start, second.end, false, Eigen::Vector2d::Zero()};
  const bool in_line = std::abs(cross(t - s, v - s)) <= 1e-9 * chord * chord;
  if (first.curved || second.curved || !in_line) {
    merged.curved = true;  // B(0.5) = (s + 2c + t) / 4 = v
    merged.curvature = relative_curvature(s, t, 2 * v - 0.5 * (s + t));
  }
  const int removed = first.end;
  panel.edges[size_t(std::min(edge, next))] = merged;
  panel.edges.erase(panel.edges.begin() + std::max(edge, next));
  panel.vertices.erase(panel.vertices.begin() + removed);
  for (Edge& e : panel.edges) {
    if (e.start > removed) --e.start;
    if (e.end > removed) --e.end;
  }
}

}  // namespace nt
