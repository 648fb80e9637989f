#include "stages/pcl/sampling.hpp"

#include <pcl/filters/farthest_point_sampling.h>
#include <pcl/filters/random_sample.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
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
