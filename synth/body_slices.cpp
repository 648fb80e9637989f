// SPDX-License-Identifier: BSD-3-Clause
#include "synth/body_slices.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace nt::synth {

std::vector<SliceLoop> slice_loops(const Body& body, double y) {
  // Each crossing point is identified by the mesh edge it lies on, so that the
  // segments of neighbouring triangles join into loops.
  std::unordered_map<long long, int> point_of_edge;
  std::vector<Eigen::Vector2d> points;
  std::vector<std::pair<int, int>> segments;
  const long long n = body.vertices.rows();
  auto crossing = [&](int a, int b) {
    const long long key = std::min(a, b) * n + std::max(a, b);
    auto [it, inserted] = point_of_edge.emplace(key, static_cast<int>(points.size()));
    if (inserted) {
      const double ya = body.vertices(a, 1), yb = body.vertices(b, 1);
      const double t = (y - ya) / (yb - ya);
      points.emplace_back(body.vertices(a, 0) + t * (body.vertices(b, 0) - body.vertices(a, 0)),
                          body.vertices(a, 2) + t * (body.vertices(b, 2) - body.vertices(a, 2)));
    }
    return it->second;
  };
  for (Eigen::Index f = 0; f < body.faces.rows(); ++f) {
    int cross[2], count = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = body.faces(f, k), b = body.faces(f, (k + 1) % 3);
      // A vertex exactly on the plane counts as above, so each edge crosses at most once.
      if ((body.vertices(a, 1) < y) != (body.vertices(b, 1) < y) && count < 2) cross[count++] = crossing(a, b);
    }
    if (count == 2) segments.emplace_back(cross[0], cross[1]);
  }
  std::vector<int> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& [a, b] : segments) parent[root(a)] = root(b);
  std::unordered_map<int, SliceLoop> loops;
  for (const auto& [a, b] : segments) {
    const int r = root(a);
    auto [it, inserted] = loops.emplace(r, SliceLoop{});
    SliceLoop& loop = it->second;
    if (inserted) loop.min_x = loop.max_x = points[a].x(), loop.min_z = loop.max_z = points[a].y();
    for (const Eigen::Vector2d& p : {points[a], points[b]}) {
      loop.min_x = std::min(loop.min_x, p.x()), loop.max_x = std::max(loop.max_x, p.x());
      loop.min_z = std::min(loop.min_z, p.y()), loop.max_z = std::max(loop.max_z, p.y());
    }
    const double length = (points[a] - points[b]).norm();
    loop.perimeter += length;
    loop.centroid += length * 0.5 * (points[a] + points[b]);
  }
  std::vector<SliceLoop> out;
  for (auto& [r, loop] : loops) {
    if (loop.perimeter > 0) loop.centroid /= loop.perimeter;
    out.push_back(loop);
  }
  std::sort(out.begin(), out.end(), [](const SliceLoop& a, const SliceLoop& b) {
    return a.perimeter != b.perimeter ? a.perimeter > b.perimeter : a.centroid.x() < b.centroid.x();
  });
  return out;
}

}  // namespace nt::synth
