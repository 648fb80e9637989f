#pragma once
// Random or farthest-point subsets of a cloud (PCL's samplers), exactly N points,
// seeded. Area-weighted sampling of a mesh surface is garment/mesh_sampling.hpp.

#include "garment/mesh_sampling.hpp"
#include "pipeline/packet.hpp"

#include <cstdint>
#include <vector>

namespace nt {

// Indices of `n` distinct points of `cloud` (random subset / farthest-point sampling).
std::vector<int> sample_random(const Cloud& cloud, int n, std::uint64_t seed);
std::vector<int> sample_farthest(const Cloud& cloud, int n, std::uint64_t seed);

}  // namespace nt
