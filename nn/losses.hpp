#pragma once
// The shape model's training losses (FACTS.md "Losses"), in standardized space:
// L = L_edge + L_loop + L_placement, plus for the baseline with stitch tags
// (from a given epoch on) the tag similarity, separation and free/stitched BCE.
//
//   nt::nn::ShapeTargets targets = nt::nn::make_targets(batch_patterns, stats);
//   nt::nn::ShapeLosses l = nt::nn::shape_losses(model->forward(points), targets, epoch);
//   l.total.backward();

#include "nn/models.hpp"
#include "nn/pattern_tensor.hpp"
#include "nn/standardization.hpp"

#include <torch/torch.h>

#include <vector>

namespace nt::nn {

// A batch of ground-truth patterns, standardized.
struct ShapeTargets {
  torch::Tensor edges;        // [B, P, E, 4], padding rows = the standardized padding value
  torch::Tensor placement;    // [B, P, 7], absent classes = standardized zeros
  torch::Tensor edge_counts;  // [B, P] int64
  std::vector<torch::Tensor> stitches;  // per garment [S, 4] (slot_a, edge_a, slot_b, edge_b)
};

ShapeTargets make_targets(const std::vector<PatternTensors>& patterns, const Standardization& stats,
                          torch::Dtype dtype = torch::kFloat32);

// MSE over all edge features (the first 4 of each predicted row), padding included.
torch::Tensor edge_loss(const torch::Tensor& predicted_edges, const torch::Tensor& target_edges);
// For each panel with >= 3 true edges, s = sum of its first (true count) predicted
// edge vectors; the mean of |s|^2 over those panels (0 when there are none).
torch::Tensor loop_loss(const torch::Tensor& predicted_edges, const torch::Tensor& edge_counts);
// MSE on quaternions plus MSE on universal translations.
torch::Tensor placement_loss(const torch::Tensor& predicted_placement, const torch::Tensor& target_placement);

struct StitchTagLosses {
  torch::Tensor similarity;  // sum over stitches of |t_a - t_b|^2, mean over garments
  torch::Tensor separation;  // sum over non-stitched pairs of stitched edges of max(0, delta - |t_i - t_j|^2), mean over garments
  torch::Tensor free_class;  // BCE of the stitched logit over the real edges
};
// predicted_edges [B, P, E, 8]: features 4..6 are the tag, 7 the stitched logit.
StitchTagLosses stitch_tag_losses(const torch::Tensor& predicted_edges, const ShapeTargets& targets, double delta = 0.3);

struct ShapeLossOptions {
  int tag_losses_from_epoch = 40;  // the tag losses join from this (0-based) epoch on
  double separation_delta = 0.3;
};

struct ShapeLosses {
  torch::Tensor total, edge, loop, placement;
  StitchTagLosses tags;  // defined for 8-feature edge outputs from tag_losses_from_epoch on
};

ShapeLosses shape_losses(const ShapePrediction& prediction, const ShapeTargets& targets, int epoch = 0,
                         const ShapeLossOptions& options = {});

}  // namespace nt::nn
