// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Horizontal cross-sections of a closed mesh: at height y, the cut is a set of
// closed curves (the torso, each arm, each leg). Private to synth/.

#include "synth/body.hpp"

#include <vector>

namespace nt::synth {

struct SliceLoop {
  double min_x = 0, max_x = 0, min_z = 0, max_z = 0;
  double perimeter = 0;
  Eigen::Vector2d centroid{0, 0};  // (x, z), perimeter-weighted
  double width() const { return max_x - min_x; }
  double depth() const { return max_z - min_z; }
  bool spans_midline() const { return min_x < 0 && max_x > 0; }
};

// The closed curves of the cut at height y, largest perimeter first.
std::vector<SliceLoop> slice_loops(const Body& body, double y);

}  // namespace nt::synth
