// SPDX-License-Identifier: BSD-3-Clause
#include "synth/cloth.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace nt::synth {

void check_cloth(const ClothMesh& cloth) {
  const Eigen::Index n = cloth.positions.rows();
  if (n < 3 || cloth.faces.rows() < 1) throw std::invalid_argument("cloth: no triangles");
  if (cloth.rest_positions.rows() != n)
    throw std::invalid_argument("cloth: " + std::to_string(cloth.rest_positions.rows()) + " rest positions for " +
                                std::to_string(n) + " vertices");
  for (Eigen::Index f = 0; f < cloth.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k)
      if (cloth.faces(f, k) < 0 || cloth.faces(f, k) >= n)
        throw std::invalid_argument("cloth: face " + std::to_string(f) + " names vertex " +
                                    std::to_string(cloth.faces(f, k)) + " of " + std::to_string(n));
    const Eigen::Vector3d a = cloth.rest_positions.row(cloth.faces(f, 0)),
                          b = cloth.rest_positions.row(cloth.faces(f, 1)),
                          c = cloth.rest_positions.row(cloth.faces(f, 2));
    if ((b - a).cross(c - a).norm() < 1e-10)
      throw std::invalid_argument("cloth: face " + std::to_string(f) + " has no area in the rest shape");
  }
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  for (Eigen::Index f = 0; f < cloth.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[static_cast<std::size_t>(cloth.faces(f, k))] = true;
  const auto unused = std::find(used.begin(), used.end(), false);
  if (unused != used.end())
    throw std::invalid_argument("cloth: vertex " + std::to_string(unused - used.begin()) + " is in no triangle");
  for (std::size_t s = 0; s < cloth.stitches.size(); ++s) {
    const auto& [a, b] = cloth.stitches[s];
    if (a < 0 || b < 0 || a >= n || b >= n || a == b)
      throw std::invalid_argument("cloth: stitch " + std::to_string(s) + " joins vertices " + std::to_string(a) +
                                  " and " + std::to_string(b) + " (of " + std::to_string(n) + ")");
  }
  if (!cloth.stitch_labels.empty() && cloth.stitch_labels.size() != cloth.stitches.size())
    throw std::invalid_argument("cloth: " + std::to_string(cloth.stitch_labels.size()) + " stitch labels for " +
                                std::to_string(cloth.stitches.size()) + " stitches");
  if (!cloth.positions.allFinite() || !cloth.rest_positions.allFinite())
    throw std::invalid_argument("cloth: positions are not finite");
}

ClothConstraints build_constraints(const ClothMesh& cloth, double density_g_per_cm2) {
  check_cloth(cloth);
  struct HalfEdge {
    int lo, hi, opposite;
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * static_cast<std::size_t>(cloth.faces.rows()));
  ClothConstraints out;
  out.mass.assign(static_cast<std::size_t>(cloth.positions.rows()), 0.0);
  auto rest = [&](int a, int b) { return (cloth.rest_positions.row(a) - cloth.rest_positions.row(b)).norm(); };
  for (Eigen::Index f = 0; f < cloth.faces.rows(); ++f) {
    const int v[3] = {cloth.faces(f, 0), cloth.faces(f, 1), cloth.faces(f, 2)};
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), v[(k + 2) % 3]});
    }
    const Eigen::Vector3d p0 = cloth.rest_positions.row(v[0]), p1 = cloth.rest_positions.row(v[1]),
                          p2 = cloth.rest_positions.row(v[2]);
    const double third = 0.5 * (p1 - p0).cross(p2 - p0).norm() * density_g_per_cm2 / 3;
    for (int k = 0; k < 3; ++k) out.mass[v[k]] += third;
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.opposite < y.opposite;
  });
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    out.stretch.push_back({half[i].lo, half[i].hi, rest(half[i].lo, half[i].hi)});
    if (j - i == 2)
      out.bend.push_back({half[i].opposite, half[i + 1].opposite, rest(half[i].opposite, half[i + 1].opposite)});
    i = j;
  }
  return out;
}

}  // namespace nt::synth
