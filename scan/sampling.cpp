// SPDX-License-Identifier: BSD-3-Clause
#include "scan/sampling.hpp"

#include "scan/scan_io.hpp"

#include <pcl/filters/farthest_point_sampling.h>
#include <pcl/filters/random_sample.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nt {
namespace {

void check_count(const Cloud& cloud, int n, const char* method) {
  if (n < 1) throw std::invalid_argument("the number of points must be positive");
  if (size_t(n) > cloud.size())
    throw std::runtime_error(std::string(method) + " sampling of " + std::to_string(n) +
                             " points from a cloud of only " + std::to_string(cloud.size()));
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

namespace {

double mean_nearest(const Eigen::MatrixX3f& from, const Cloud& to) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(to.makeShared());
  std::vector<int> index(1);
  std::vector<float> distance2(1);
  double sum = 0;
  for (Eigen::Index i = 0; i < from.rows(); ++i) {
    tree.nearestKSearch(pcl::PointXYZ(from(i, 0), from(i, 1), from(i, 2)), 1, index, distance2);
    sum += std::sqrt(double(distance2[0]));
  }
  return sum / double(from.rows());
}

}  // namespace

Chamfer chamfer_distance(const Eigen::MatrixX3f& a, const Eigen::MatrixX3f& b) {
  if (a.rows() == 0 || b.rows() == 0) throw std::invalid_argument("chamfer_distance: an empty point set");
  Chamfer c;
  c.a_to_b = mean_nearest(a, *make_cloud(b));
  c.b_to_a = mean_nearest(b, *make_cloud(a));
  return c;
}

}  // namespace nt
