// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Scan imitation, as the NeuralTailor dataset made its corrupted meshes: a 3D
// scanner sees a garment only where a line of sight reaches a camera around it.
// A camera surface (an open-bottom box around garment and body, width and depth
// 1.2x the larger horizontal extent, height 1.5x the vertical extent) is the
// target; from each garment face centre `rays` rays go in uniformly random
// directions, and a ray is visible when it reaches the box (not its open
// bottom) without hitting the body or the garment. Faces with fewer than
// `min_visible` visible rays are removed.
//
//   auto keep = nt::synth::visible_faces(garment_v, garment_f, body_v, body_f, {});
//   nt::TriangleMesh scanned = nt::synth::keep_faces(garment, keep);

#include "garment/mesh_io.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace nt::synth {

struct ScanImitationOptions {
  int rays = 30;
  int min_visible = 4;
  std::uint64_t seed = 0;
  float box_width_factor = 1.2f;   // of the larger horizontal extent
  float box_height_factor = 1.5f;  // of the vertical extent
};

// Per garment face: does a scanner see it? Occluders are the garment itself and the body.
std::vector<bool> visible_faces(const TriangleMesh& garment, const TriangleMesh& body,
                                const ScanImitationOptions& options);

// The mesh with only the kept faces; vertices no face uses are dropped.
// `vertex_map` (optional) receives, per new vertex, its index in the input.
TriangleMesh keep_faces(const TriangleMesh& mesh, const std::vector<bool>& keep,
                        std::vector<int>* vertex_map = nullptr);

// The faces of `mesh` a scanner around it would see (the body occluding),
// with the vertex labels carried over.
Mesh imitate_scan(const Mesh& mesh, const TriangleMesh& body, const ScanImitationOptions& options);

}  // namespace nt::synth
