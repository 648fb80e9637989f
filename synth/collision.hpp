// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Signed distance to a closed triangle mesh (the body, or any collider), on a
// regular grid, read by trilinear interpolation: O(1) per query.
//
//   nt::synth::DistanceField sdf = nt::synth::DistanceField::build(body.vertices, body.faces);
//   Eigen::Vector3d normal;
//   double d = sdf.distance(p, normal);   // < 0 inside; normal = unit gradient
//
// Building (grid 0.5 cm, margin 8 cm): the sign of every node from winding
// numbers counted along grid lines in X, Y and Z (the majority of the three
// decides, so a few holes or overlapping shells do not flip it); exact
// distances (CGAL AABB tree closest points) at the nodes within a band around
// the surface, and a 4x coarser exact grid, interpolated, farther out.
// For the default body: 245 x 365 x 121 nodes, 43 MB, about 3 s to build on
// one core, so build_cached() keeps it in a file (reads back in ~0.05 s).

#include "synth/body.hpp"

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace nt::synth {

struct DistanceFieldSettings {
  // 0.5 cm keeps the interpolation error at the body's creases (armpits,
  // crotch, fingers) below the 0.3 cm penetration gate; on the smooth torso it
  // is far below.
  double spacing_cm = 0.5;
  double margin_cm = 8;        // grid extends this far beyond the mesh bounds
  double exact_band_cm = 3.0;  // nodes closer than this get exact distances
};

class DistanceField {
 public:
  static DistanceField build(const Vertices& vertices, const Triangles& faces,
                             const DistanceFieldSettings& settings = {});
  // As build(), but reads / writes `cache_dir/sdf_<hash of mesh and settings>.bin`.
  static DistanceField build_cached(const Vertices& vertices, const Triangles& faces,
                                    const std::filesystem::path& cache_dir, const DistanceFieldSettings& settings = {});

  double distance(const Eigen::Vector3d& p) const;
  // Also the unit gradient (the outward normal near the surface).
  double distance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const;
  // The distance, and the gradient only where the distance is below `limit`
  // (else `gradient` is left as it is): a collision test needs the normal
  // only where a point touches.
  double distance_within(const Eigen::Vector3d& p, double limit, Eigen::Vector3d& gradient) const;

  // Bounds of the mesh the field was built from (min row 0, max row 1).
  const Eigen::Matrix<double, 2, 3>& mesh_bounds() const { return mesh_bounds_; }
  double spacing() const { return h_; }
  Eigen::Vector3i size() const { return n_; }
  double build_seconds() const { return build_seconds_; }

  void save(const std::filesystem::path& file) const;
  static DistanceField load(const std::filesystem::path& file);

 private:
  double sample(const Eigen::Vector3d& p, Eigen::Vector3d* gradient, double gradient_below) const;
  float node(int i, int j, int k) const { return values_[(static_cast<std::size_t>(k) * n_.y() + j) * n_.x() + i]; }
  Eigen::Vector3d origin_{0, 0, 0};
  double h_ = 1;
  Eigen::Vector3i n_{0, 0, 0};
  std::vector<float> values_;
  Eigen::Matrix<double, 2, 3> mesh_bounds_ = Eigen::Matrix<double, 2, 3>::Zero();
  double build_seconds_ = 0;
};

}  // namespace nt::synth
