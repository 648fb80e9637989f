// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Standardization of the networks' inputs and targets (FACTS.md): points per
// axis mean/std; edge features mean/std over real (non-padding) rows with the
// shift of the edge vector (ex, ey) fixed at 0, so standardized edge vectors of
// a closed loop still sum to zero; quaternions and universal translations
// min-max to [0, 1] over present panels. q and -q are one rotation: each panel
// class has a reference quaternion (the principal direction of its training
// rotations) and targets take the sign that lies on its side, so a back panel
// turned 180 degrees about Y gets one target, not two that differ by floating-
// point noise in w. Statistics come from the training set and are saved with the
// model.
//
//   nt::nn::Standardization stats = nt::nn::fit_standardization(train_patterns, train_clouds);
//   torch::Tensor x = stats.standardize_points(cloud);           // [..., 3]
//   torch::Tensor e = stats.unstandardize_edges(prediction.edges);

#include "nn/pattern_tensor.hpp"

#include <torch/torch.h>

#include <array>
#include <string>
#include <vector>

namespace nt::nn {

struct Standardization {
  std::array<double, 3> point_mean{0, 0, 0};
  std::array<double, 3> point_std{1, 1, 1};
  std::array<double, 4> edge_mean{0, 0, 0, 0};  // (ex, ey, cx, cy); ex, ey stay 0
  std::array<double, 4> edge_std{1, 1, 1, 1};
  std::array<double, 7> placement_min{0, 0, 0, 0, 0, 0, 0};  // quaternion xyzw, translation
  std::array<double, 7> placement_range{1, 1, 1, 1, 1, 1, 1};
  // Per panel slot, the reference (x, y, z, w) of its rotations' hemisphere; empty: w >= 0.
  std::vector<std::array<double, 4>> rotation_reference;

  // Each works on the last dimension (3, 4 or 7 values) of any shape and keeps the dtype.
  torch::Tensor standardize_points(const torch::Tensor& points) const;
  torch::Tensor unstandardize_points(const torch::Tensor& points) const;
  torch::Tensor standardize_edges(const torch::Tensor& edges) const;  // the first 4 features
  torch::Tensor unstandardize_edges(const torch::Tensor& edges) const;
  torch::Tensor standardize_placement(const torch::Tensor& placement) const;
  torch::Tensor unstandardize_placement(const torch::Tensor& placement) const;
  // placement [..., P, 7] (raw) with each slot's quaternion on its reference's side.
  torch::Tensor canonical_placement(const torch::Tensor& placement) const;

  bool operator==(const Standardization& o) const;
};

// From training patterns and clouds ([N, 3] each, cm); without clouds the point
// statistics stay identity. A statistic with zero spread gets scale 1.
Standardization fit_standardization(const std::vector<PatternTensors>& patterns,
                                    const std::vector<torch::Tensor>& clouds = {});

// JSON text (an object) and back; parse errors name `source` and the key.
std::string format_standardization(const Standardization& stats);
Standardization parse_standardization(const std::string& json_text, const std::string& source);

}  // namespace nt::nn
