// SPDX-License-Identifier: BSD-3-Clause
#include "garment/edge_loops.hpp"

#include "garment/errors.hpp"
#include "garment/geometry.hpp"

#include <map>
#include <string>

namespace nt {
namespace {

void check_vertices_exist(const Panel& panel) {
  const int n = static_cast<int>(panel.vertices.size());
  for (std::size_t i = 0; i < panel.edges.size(); ++i) {
    const Edge& e = panel.edges[i];
    if (e.start < 0 || e.start >= n || e.end < 0 || e.end >= n)
      throw PatternError("panel '" + panel.name + "': edges[" + std::to_string(i) +
                         "] refers to a vertex that does not exist (panel has " + std::to_string(n) +
                         " vertices); cannot normalize its edge loop");
  }
}

bool is_clockwise(const Panel& panel) { return signed_area(panel) < 0; }

// Index of the edge whose start vertex is nearest the low-left bounding-box corner.
std::size_t start_edge(const Panel& panel) {
  if (panel.edges.empty()) return 0;
  Eigen::Vector2d corner = panel.vertices[panel.edges[0].start];
  for (const Edge& e : panel.edges) corner = corner.cwiseMin(panel.vertices[e.start]);
  std::size_t best = 0;
  double best_distance = (panel.vertices[panel.edges[0].start] - corner).squaredNorm();
  for (std::size_t i = 1; i < panel.edges.size(); ++i) {
    const double distance = (panel.vertices[panel.edges[i].start] - corner).squaredNorm();
    if (distance < best_distance) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace

std::vector<int> normalize_edge_loop(Panel& panel) {
  check_vertices_exist(panel);
  const std::size_t n = panel.edges.size();
  std::vector<int> new_index(n);
  for (std::size_t i = 0; i < n; ++i) new_index[i] = static_cast<int>(i);

  if (is_clockwise(panel)) {
    std::vector<Edge> reversed;
    reversed.reserve(n);
    for (std::size_t i = n; i-- > 0;) {
      Edge e = panel.edges[i];
      std::swap(e.start, e.end);
      if (e.curved) e.curvature = Eigen::Vector2d(1 - e.curvature.x(), -e.curvature.y());
      new_index[i] = static_cast<int>(reversed.size());
      reversed.push_back(e);
    }
    panel.edges = std::move(reversed);
  }

  const std::size_t first = start_edge(panel);
  if (first != 0) {
    std::vector<Edge> rotated(panel.edges.begin() + first, panel.edges.end());
    rotated.insert(rotated.end(), panel.edges.begin(), panel.edges.begin() + first);
    panel.edges = std::move(rotated);
    for (int& index : new_index) index = static_cast<int>((index + n - first) % n);
  }
  return new_index;
}

bool edge_loop_is_normalized(const Panel& panel) {
  check_vertices_exist(panel);
  return !is_clockwise(panel) && start_edge(panel) == 0;
}

void normalize_edge_loops(Pattern& pattern) {
  std::map<std::string, std::vector<int>> new_index;
  for (Panel& panel : pattern.panels) new_index[panel.name] = normalize_edge_loop(panel);
  for (Stitch& stitch : pattern.stitches) {
    for (EdgeRef* side : {&stitch.a, &stitch.b}) {
      const auto it = new_index.find(side->panel);
      // References to missing panels or edges are validate()'s to report; leave them.
      if (it != new_index.end() && side->edge >= 0 && side->edge < static_cast<int>(it->second.size()))
        side->edge = it->second[side->edge];
    }
  }
}

}  // namespace nt
