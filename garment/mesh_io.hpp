// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Triangle meshes as the dataset stores them: Wavefront OBJ (v and f lines) and
// a per-vertex segmentation file (one panel name, "stitch" or "None" a line).
// Point-cloud formats go through PCL in stages/; this is for the dataset layout,
// which garment/ and nn/ read without PCL.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace nt {

struct TriangleMesh {
  Eigen::MatrixX3f vertices;  // cm
  Eigen::MatrixX3i faces;
};

// A triangle mesh whose vertices may carry labels: `labels` (optional) index
// `label_names`, one per vertex.
struct Mesh : TriangleMesh {
  std::vector<int> labels;
  std::vector<std::string> label_names;
};

// Reads v and f records (f with any of v, v/vt, v/vt/vn, v//vn; polygons split
// into fans; negative indices count from the end). Throws FileError / a
// std::runtime_error naming file:line and the problem.
TriangleMesh read_obj(const std::filesystem::path& file);
void write_obj(const TriangleMesh& mesh, const std::filesystem::path& file);  // atomic

std::vector<std::string> read_segmentation_labels(const std::filesystem::path& file);
void write_segmentation_labels(const std::vector<std::string>& labels, const std::filesystem::path& file);  // atomic

}  // namespace nt
