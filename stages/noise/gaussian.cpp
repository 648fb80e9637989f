// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/registry.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <random>

namespace nt {

class GaussianNoise : public Stage {
  double sigma_cm_ = 0;
  int seed_ = 0;

  void declare(Params& p) override {
    p.add("sigma", &sigma_cm_, 0.0, "Standard deviation of the noise added to each coordinate, cm").range(0, 100);
    p.add("seed", &seed_, 0, "Random seed (combined with the input's id)");
  }
  Needs needs() const override { return Data::Cloud; }
  Data provides() const override { return Data::Cloud; }

  void run(Packet& packet) const override {
    if (sigma_cm_ == 0) return;
    std::mt19937_64 rng(packet.seed_for(std::uint64_t(seed_)));
    std::normal_distribution<float> noise(0.f, float(sigma_cm_));
    auto cloud = std::make_shared<Cloud>(*packet.cloud);
    for (auto& p : *cloud) {
      p.x += noise(rng);
      p.y += noise(rng);
      p.z += noise(rng);
    }
    packet.cloud = cloud;
  }
};

NT_REGISTER_STAGE(GaussianNoise, "noise.gaussian", "Add Gaussian noise N(0, sigma) in cm to every point coordinate");

}  // namespace nt
