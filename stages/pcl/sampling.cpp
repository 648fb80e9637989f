#include "stages/pcl/sampling.hpp"

#include <pcl/filters/farthest_point_sampling.h>
#include <pcl/filters/random_sample.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace nt {
namespace {

void check_count(const Cloud& cloud, int n, const char* method) {
  if (n < 1) throw std::invalid_argument("the number of points must be positive");
  if (size_t(n) > cloud.size())
    throw std::runtime_error(std::string(method) + " sampling of " + std::to_string(n) + " points from a cloud of only " +
                             std::to_string(cloud.size()));
}

template <class Sampler>
std::vector<int> run_sampler(Sampler& sampler, const Cloud& cloud, int n, std::uint64_t seed) {
  auto input = std::make_shared<Cloud>(cloud);
  sampler.setInputCloud(input);
  sampler.setSample(unsigned(n));
  sampler.setSeed(unsigned(seed & 0xffffffffu));
  pcl::Indices indices;
  sampler.filter(indices);
  if (indices.size() != size_t(n))
    throw std::runtime_error("sampler returned " + std::to_string(indices.size()) + " points instead of " +
                             std::to_string(n));
  return std::vector<int>(indices.begin(), indices.end());
}

}  // namespace

SurfaceSample sample_surface(const Mesh& mesh, int n, std::uint64_t seed) {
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

std::vector<int> sample_random(const Cloud& cloud, int n, std::uint64_t seed) {
  check_count(cloud, n, "random");
  pcl::RandomSample<pcl::PointXYZ> sampler;
  return run_sampler(sampler, cloud, n, seed);
}

std::vector<int> sample_farthest(const Cloud& cloud, int n, std::uint64_t seed) {
  check_count(cloud, n, "farthest-point");
  pcl::FarthestPointSampling<pcl::PointXYZ> sampler;
  return run_sampler(sampler, cloud, n, seed);
}

}  // namespace nt
