// SPDX-License-Identifier: BSD-3-Clause
#include "nn/losses.hpp"
#include "nn/models.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

namespace nt::nn {
namespace {

// A smooth random cloud: points on a randomly stretched, shifted sphere.
torch::Tensor smooth_cloud(int64_t n) {
  const torch::Tensor dir =
      torch::nn::functional::normalize(torch::randn({n, 3}), torch::nn::functional::NormalizeFuncOptions().dim(1));
  return dir * (torch::rand({1, 3}) * 30 + 20) + torch::randn({1, 3}) * 10;
}

TEST(Training, AdamStepsLowerTheLossOnATinyDataset) {
  test::use_two_threads();
  torch::manual_seed(21);
  const PanelClasses classes = PanelClasses::defaults();
  // Four garments: the hand-made pattern, stretched per garment, each with its own cloud.
  std::vector<PatternTensors> patterns;
  std::vector<torch::Tensor> clouds;
  for (int g = 0; g < 4; ++g) {
    Pattern p = test::three_panel_pattern();
    for (Panel& panel : p.panels)
      for (Eigen::Vector2d& v : panel.vertices) v *= 1.0 + 0.15 * g;
    patterns.push_back(pattern_to_tensors(p, classes));
    clouds.push_back(smooth_cloud(128));
  }
  const Standardization stats = fit_standardization(patterns, clouds);
  const ShapeTargets targets = make_targets(patterns, stats);
  std::vector<torch::Tensor> standardized;
  for (const torch::Tensor& c : clouds) standardized.push_back(stats.standardize_points(c));
  const torch::Tensor points = torch::stack(standardized).to(torch::kFloat32);

  NeuralTailor model(test::small_neuraltailor());
  torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(1e-2));
  double first = 0, last = 0;
  for (int step = 0; step < 30; ++step) {
    adam.zero_grad();
    const ShapeLosses l = shape_losses(model->forward(points), targets);
    l.total.backward();
    adam.step();
    if (step == 0) first = l.total.item<double>();
    last = l.total.item<double>();
  }
  EXPECT_LT(last, 0.5 * first) << "first " << first << ", last " << last;
}

}  // namespace
}  // namespace nt::nn
