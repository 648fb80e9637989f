// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Random or farthest-point subsets of a cloud (PCL's samplers), exactly N points,
// seeded, and the Chamfer distance between two point sets (PCL's kd-tree).
// Area-weighted sampling of a mesh surface is garment/mesh_sampling.hpp.

#include "garment/mesh_sampling.hpp"
#include "scan/cloud.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace nt {

// Indices of `n` distinct points of `cloud` (random subset / farthest-point sampling).
std::vector<int> sample_random(const Cloud& cloud, int n, std::uint64_t seed);
std::vector<int> sample_farthest(const Cloud& cloud, int n, std::uint64_t seed);

struct Chamfer {
  double a_to_b = 0;  // mean distance from a point of a to the nearest of b
  double b_to_a = 0;
  double symmetric() const { return (a_to_b + b_to_a) / 2; }
};

// Both ways, in the points' units. Throws std::invalid_argument for an empty set.
Chamfer chamfer_distance(const Eigen::MatrixX3f& a, const Eigen::MatrixX3f& b);

}  // namespace nt
