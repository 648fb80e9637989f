// SPDX-License-Identifier: BSD-3-Clause
#include "synth/body.hpp"

#include "garment/errors.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

namespace nt::synth {
namespace {

bool is_skin_mesh(const std::string& name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* word : {"eye", "brow", "lash", "teeth", "tooth", "tongue", "hair"})
    if (lower.find(word) != std::string::npos) return false;
  return true;
}

struct Soup {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> triangles;
};

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Soup& soup,
             std::vector<std::string>& skipped) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const std::string name = mesh.mName.C_Str();
    if (!is_skin_mesh(name) || !(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) {
      skipped.push_back(name);
      continue;
    }
    const int base = static_cast<int>(soup.points.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      soup.points.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      soup.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, soup, skipped);
}

// Mesh files split vertices along texture seams; weld them back by position.
std::vector<int> weld(const std::vector<Eigen::Vector3d>& points, double tolerance, int& count) {
  std::map<std::tuple<long long, long long, long long>, int> index;
  std::vector<int> id(points.size());
  count = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto key = std::make_tuple(std::llround(points[i].x() / tolerance), std::llround(points[i].y() / tolerance),
                                     std::llround(points[i].z() / tolerance));
    auto [it, inserted] = index.emplace(key, count);
    if (inserted) ++count;
    id[i] = it->second;
  }
  return id;
}

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

std::filesystem::path default_body_model() { return NT_BODY_MODEL_DEFAULT; }

Eigen::Matrix<double, 2, 3> bounds(const Vertices& vertices) {
  Eigen::Matrix<double, 2, 3> b;
  b.row(0) = vertices.colwise().minCoeff();
  b.row(1) = vertices.colwise().maxCoeff();
  return b;
}

Body load_body(const std::filesystem::path& file) {
  const std::string where = "body model " + file.string();
  if (!std::filesystem::exists(file)) throw FileError(where + ": no such file");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
  if (!scene || !scene->mRootNode) throw FileError(where + ": assimp cannot read it: " + importer.GetErrorString());

  Body body;
  body.source = file;
  Soup soup;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), soup, body.skipped_meshes);
  if (soup.triangles.empty()) throw FileError(where + ": no triangle mesh of skin in the scene");

  Eigen::Vector3d lo = soup.points[0], hi = soup.points[0];
  for (const auto& p : soup.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  int count = 0;
  const std::vector<int> id = weld(soup.points, 1e-6 * (hi - lo).norm(), count);

  // Keep the largest connected piece: stray helper geometry is not skin.
  std::vector<int> parent(count);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : soup.triangles)
    for (int k = 1; k < 3; ++k) parent[find_root(parent, id[t[k]])] = find_root(parent, id[t[0]]);
  std::vector<int> size(count, 0);
  for (int v = 0; v < count; ++v) ++size[find_root(parent, v)];
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());

  std::vector<int> new_index(count, -1);
  std::vector<Eigen::Vector3d> welded(count);
  for (std::size_t i = 0; i < soup.points.size(); ++i) welded[id[i]] = soup.points[i];
  int kept = 0;
  for (int v = 0; v < count; ++v)
    if (find_root(parent, v) == largest) new_index[v] = kept++;
  body.vertices.resize(kept, 3);
  for (int v = 0; v < count; ++v)
    if (new_index[v] >= 0) body.vertices.row(new_index[v]) = welded[v].transpose();
  std::vector<Eigen::Vector3i> faces;
  for (const auto& t : soup.triangles) {
    const Eigen::Vector3i f(new_index[id[t[0]]], new_index[id[t[1]]], new_index[id[t[2]]]);
    if (f.minCoeff() < 0 || f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    faces.push_back(f);
  }
  body.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) body.faces.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();

  // Units from the standing height: a person is 1-2.5 m tall.
  Eigen::Matrix<double, 2, 3> b = bounds(body.vertices);
  const Eigen::Vector3d extent = (b.row(1) - b.row(0)).transpose();
  if (extent.y() < extent.x() || extent.y() < extent.z())
    throw FileError(where + ": Y is not the longest extent (" + std::to_string(extent.x()) + " x " +
                    std::to_string(extent.y()) + " x " + std::to_string(extent.z()) +
                    "); expected a standing body with Y up");
  double scale = 0;
  for (double s : {100.0, 1.0, 0.1})
    if (extent.y() * s >= 100 && extent.y() * s <= 250) scale = s;
  if (scale == 0)
    throw FileError(where + ": height " + std::to_string(extent.y()) + " is not a person's height in m, cm or mm");
  // Standing on Y = 0, centred on X = 0 (the sagittal plane) and on the feet in Z.
  const double floor_y = b(0, 1), centre_x = 0.5 * (b(0, 0) + b(1, 0));
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    body.vertices(v, 0) = (body.vertices(v, 0) - centre_x) * scale;
    body.vertices(v, 1) = (body.vertices(v, 1) - floor_y) * scale;
    body.vertices(v, 2) *= scale;
  }

  // Facing: the toes point forward, so the feet reach further from the ankles
  // forward than backward.
  double foot_min = 1e30, foot_max = -1e30, ankle_sum = 0;
  int ankle_count = 0;
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    const double y = body.vertices(v, 1), z = body.vertices(v, 2);
    if (y < 3) foot_min = std::min(foot_min, z), foot_max = std::max(foot_max, z);
    if (y > 8 && y < 12) ankle_sum += z, ++ankle_count;
  }
  if (ankle_count == 0) throw FileError(where + ": no vertices at ankle height (8-12 cm)");
  const double ankle_z = ankle_sum / ankle_count;
  if (foot_max - ankle_z < ankle_z - foot_min) {  // facing -Z: turn half around Y
    body.vertices.col(0) *= -1;
    body.vertices.col(2) *= -1;
  }

  // Outward orientation: positive enclosed volume.
  double volume = 0;
  for (Eigen::Index f = 0; f < body.faces.rows(); ++f) {
    const Eigen::Vector3d a = body.vertices.row(body.faces(f, 0)), c = body.vertices.row(body.faces(f, 1)),
                          d = body.vertices.row(body.faces(f, 2));
    volume += a.dot(c.cross(d)) / 6;
  }
  if (volume < 0) body.faces.col(1).swap(body.faces.col(2));
  return body;
}

}  // namespace nt::synth
