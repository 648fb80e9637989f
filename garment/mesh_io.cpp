// SPDX-License-Identifier: BSD-3-Clause
#include "garment/mesh_io.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace nt {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, size_t line, const std::string& why) {
  throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + why);
}

}  // namespace

TriangleMesh read_obj(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError(file.string() + ": cannot read the file (does it exist?)");
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> faces;
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream s(line);
    std::string tag;
    if (!(s >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      Eigen::Vector3f v;
      if (!(s >> v.x() >> v.y() >> v.z())) fail(file, number, "a vertex needs three numbers");
      if (!v.allFinite()) fail(file, number, "vertex with a non-finite coordinate");
      vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> idx;
      std::string token;
      while (s >> token) {
        int i = 0;
        if (std::sscanf(token.c_str(), "%d", &i) != 1 || i == 0) fail(file, number, "bad face index \"" + token + "\"");
        i = i > 0 ? i - 1 : int(vertices.size()) + i;
        if (i < 0 || i >= int(vertices.size()))
          fail(file, number, "face references vertex " + token + " of " + std::to_string(vertices.size()));
        idx.push_back(i);
      }
      if (idx.size() < 3) fail(file, number, "a face needs at least three vertices");
      for (size_t k = 1; k + 1 < idx.size(); ++k) faces.emplace_back(idx[0], idx[k], idx[k + 1]);
    }
  }
  TriangleMesh mesh;
  mesh.vertices.resize(Eigen::Index(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i) mesh.vertices.row(Eigen::Index(i)) = vertices[i].transpose();
  mesh.faces.resize(Eigen::Index(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) mesh.faces.row(Eigen::Index(i)) = faces[i].transpose();
  return mesh;
}

void write_obj(const TriangleMesh& mesh, const std::filesystem::path& file) {
  std::string out;
  out.reserve(size_t(mesh.vertices.rows()) * 32 + size_t(mesh.faces.rows()) * 24);
  char buf[96];
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "v %.4f %.4f %.4f\n", mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2));
    out += buf;
  }
  for (Eigen::Index i = 0; i < mesh.faces.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "f %d %d %d\n", mesh.faces(i, 0) + 1, mesh.faces(i, 1) + 1, mesh.faces(i, 2) + 1);
    out += buf;
  }
  write_file_atomic(file, out);
}

std::vector<std::string> read_segmentation_labels(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError(file.string() + ": cannot read the segmentation file");
  std::vector<std::string> labels;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    labels.push_back(line);
  }
  while (!labels.empty() && labels.back().empty()) labels.pop_back();
  return labels;
}

void write_segmentation_labels(const std::vector<std::string>& labels, const std::filesystem::path& file) {
  std::string out;
  for (const auto& l : labels) out += l + "\n";
  write_file_atomic(file, out);
}

}  // namespace nt
