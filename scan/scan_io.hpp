// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading scans (meshes and point clouds) through PCL into the packet's plain types.
//
//   nt::Scan scan = nt::read_scan("shirt.ply", /*to_cm=*/100.0);  // a file in metres
//   if (scan.mesh) ... else scan.cloud ...

#include "garment/mesh_io.hpp"
#include "scan/cloud.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nt {

struct Scan {
  std::optional<Mesh> mesh;      // when the file has faces
  std::shared_ptr<Cloud> cloud;  // when it has none
};

// Extensions read_scan accepts, lower case with the dot.
const std::vector<std::string>& scan_extensions();

// Reads PLY, OBJ, STL (ASCII or binary), PCD, XYZ or TXT; scales coordinates by `to_cm`. Throws
// std::runtime_error naming the file and what is wrong with it: missing, empty,
// unknown extension, unreadable or truncated, no points, non-finite coordinates,
// faces that reference missing vertices.
Scan read_scan(const std::filesystem::path& file, double to_cm = 1.0);

// Points of a cloud as a plain matrix, and back.
Eigen::MatrixX3f cloud_points(const Cloud& cloud);
std::shared_ptr<Cloud> make_cloud(const Eigen::MatrixX3f& points);

}  // namespace nt
