// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A piece of cloth to drape: one triangle mesh holding all panels, placed in
// 3D around the body, with each vertex's position in its flat panel (the rest
// shape) and the stitches as vertex pairs that the simulation sews together.

#include "synth/body.hpp"

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace nt::synth {

struct ClothMesh {
  Vertices positions;       // cm, world frame, as placed before draping
  Vertices rest_positions;  // cm, the flat panel layout (z = 0) or any rest shape; same rows
  Triangles faces;
  std::vector<std::array<int, 2>> stitches;  // vertex pairs to sew; may start far apart
  // Optional, one per stitch pair: the seam it belongs to, in words, for the
  // drape's messages ("stitch 3: top_front edge 1 to top_back edge 7").
  std::vector<std::string> stitch_labels;
};

// Throws std::invalid_argument naming the first inconsistency (sizes, indices,
// a degenerate rest triangle, a stitch joining a vertex to itself).
void check_cloth(const ClothMesh& cloth);

// The constraint topology the simulator works on, derived once per mesh.
struct ClothConstraints {
  struct Pair {
    int a, b;
    double rest;  // cm
  };
  std::vector<Pair> stretch;  // mesh edges, rest = length in the rest shape
  std::vector<Pair> bend;     // across each interior edge: its two opposite vertices
  std::vector<double> mass;   // g, from the rest area and the fabric's areal density
};

ClothConstraints build_constraints(const ClothMesh& cloth, double density_g_per_cm2);

}  // namespace nt::synth
