#pragma once
// Point sampling: area-weighted points on a mesh surface, and random or
// farthest-point subsets of a cloud (PCL's samplers). All exactly N points, seeded.

#include "pipeline/packet.hpp"

#include <cstdint>
#include <vector>

namespace nt {

struct SurfaceSample {
  Eigen::MatrixX3f points;
  std::vector<int> faces;  // the face each point lies on
};

// `n` points uniformly distributed over the surface area (a triangle twice as
// large gets twice the points). Throws when the mesh has no faces of positive area.
SurfaceSample sample_surface(const Mesh& mesh, int n, std::uint64_t seed);

// Indices of `n` distinct points of `cloud` (random subset / farthest-point sampling).
std::vector<int> sample_random(const Cloud& cloud, int n, std::uint64_t seed);
std::vector<int> sample_farthest(const Cloud& cloud, int n, std::uint64_t seed);

}  // namespace nt
