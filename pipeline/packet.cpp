// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/packet.hpp"

namespace nt {

std::uint64_t Packet::seed_for(std::uint64_t stage_seed) const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the id
  for (unsigned char c : id) h = (h ^ c) * 1099511628211ull;
  std::uint64_t z = h + stage_seed * 0x9E3779B97F4A7C15ull;  // splitmix64 finaliser
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace nt
