// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Points on a mesh surface, uniformly by area (a triangle twice as large gets
// twice the points): how the networks' input clouds are drawn from garments.

#include "garment/mesh_io.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace nt {

struct SurfaceSample {
  Eigen::MatrixX3f points;
  std::vector<int> faces;  // the face each point lies on
};

// `n` points, seeded. Throws when the mesh has no faces of positive area.
SurfaceSample sample_surface(const TriangleMesh& mesh, int n, std::uint64_t seed);

// Face f of `mesh`: its area and its centre (the mean of its corners).
struct FaceArea {
  double area;
  Eigen::Vector3d centre;
};
FaceArea face_area(const TriangleMesh& mesh, Eigen::Index f);

// The centroid of the surface (each triangle weighted by its area): where the
// networks' frame has its origin, the same for a mesh however it is tessellated.
// Throws when the mesh has no faces of positive area.
Eigen::Vector3d area_centroid(const TriangleMesh& mesh);

struct CachedSurface {
  Eigen::MatrixX3f points;
  Eigen::Vector3d centroid;  // area_centroid of the mesh
};

// The points of `mesh_file` sampled once and kept in `cache_dir` (a small binary
// file named after the mesh path, point count and seed) with the mesh's area
// centroid, so that training reads each garment's cloud from disk instead of
// sampling it every epoch. A cache file that does not match is rebuilt.
CachedSurface cached_surface_sample(const std::filesystem::path& mesh_file, int n, std::uint64_t seed,
                                    const std::filesystem::path& cache_dir);

}  // namespace nt
