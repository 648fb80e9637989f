// SPDX-License-Identifier: BSD-3-Clause
#include "garment/mesh_sampling.hpp"

#include "garment/atomic_file.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <stdexcept>

namespace nt {

SurfaceSample sample_surface(const TriangleMesh& mesh, int n, std::uint64_t seed) {
  if (n < 1) throw std::invalid_argument("the number of points must be positive");
  if (mesh.faces.rows() == 0) throw std::runtime_error("the mesh has no faces to sample");
  std::vector<double> cumulative(size_t(mesh.faces.rows()));
  double total = 0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0)).cast<double>();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1)).cast<double>();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2)).cast<double>();
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[size_t(f)] = total;
  }
  if (!(total > 0)) throw std::runtime_error("the mesh's faces have no area to sample");

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SurfaceSample out;
  out.points.resize(n, 3);
  out.faces.resize(size_t(n));
  for (int i = 0; i < n; ++i) {
    const double pick = unit(rng) * total;
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    const Eigen::Index f = std::min<Eigen::Index>(it - cumulative.begin(), mesh.faces.rows() - 1);
    // Uniform on the triangle: fold the unit square onto it.
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const Eigen::RowVector3f a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::RowVector3f b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::RowVector3f c = mesh.vertices.row(mesh.faces(f, 2));
    out.points.row(i) = a + float(u) * (b - a) + float(v) * (c - a);
    out.faces[size_t(i)] = int(f);
  }
  return out;
}

FaceArea face_area(const TriangleMesh& mesh, Eigen::Index f) {
  const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0)).cast<double>();
  const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1)).cast<double>();
  const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2)).cast<double>();
  return {0.5 * (b - a).cross(c - a).norm(), (a + b + c) / 3};
}

Eigen::Vector3d area_centroid(const TriangleMesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const FaceArea face = face_area(mesh, f);
    sum += face.area * face.centre;
    total += face.area;
  }
  if (!(total > 0)) throw std::runtime_error("the mesh's faces have no area (no centroid)");
  return sum / total;
}

CachedSurface cached_surface_sample(const std::filesystem::path& mesh_file, int n, std::uint64_t seed,
                                    const std::filesystem::path& cache_dir) {
  const std::string key = std::filesystem::absolute(mesh_file).lexically_normal().string();
  const size_t h = std::hash<std::string>{}(key + "#" + std::to_string(n) + "#" + std::to_string(seed));
  const auto cache = cache_dir / (mesh_file.stem().string() + "_" + std::to_string(h) + ".pts");
  const std::string magic = "ntpts2";  // magic, int32 count, 3 doubles centroid, count * 3 floats
  std::error_code ec;
  const auto mesh_time = std::filesystem::last_write_time(mesh_file, ec);
  if (!ec && std::filesystem::exists(cache) && std::filesystem::last_write_time(cache, ec) >= mesh_time) {
    std::ifstream in(cache, std::ios::binary);
    char head[6];
    std::int32_t count = 0;
    double c[3];
    if (in.read(head, 6) && std::memcmp(head, magic.data(), 6) == 0 && in.read(reinterpret_cast<char*>(&count), 4) &&
        count == n && in.read(reinterpret_cast<char*>(c), sizeof c)) {
      Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> pts(n, 3);
      if (in.read(reinterpret_cast<char*>(pts.data()), std::streamsize(sizeof(float) * 3 * size_t(n))))
        return {pts, Eigen::Vector3d(c[0], c[1], c[2])};
    }
  }
  const TriangleMesh mesh = read_obj(mesh_file);
  CachedSurface out{sample_surface(mesh, n, seed).points, area_centroid(mesh)};
  Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> row_major = out.points;
  std::string bytes = magic;
  const std::int32_t count = n;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  bytes.append(reinterpret_cast<const char*>(out.centroid.data()), sizeof(double) * 3);
  bytes.append(reinterpret_cast<const char*>(row_major.data()), sizeof(float) * 3 * size_t(n));
  std::filesystem::create_directories(cache_dir);
  write_file_atomic(cache, bytes);
  return out;
}

}  // namespace nt
