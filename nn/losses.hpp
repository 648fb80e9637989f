// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The shape model's training losses (FACTS.md "Losses"), in standardized space:
// L = L_edge + L_loop + L_placement + L_presence + L_rows, plus for the baseline
// with stitch tags (from a given epoch on) the tag similarity, separation and
// free/stitched BCE.
//
// - L_edge: squared error of the 4 edge features over the real rows of present
//   panels only (padding is the row logits' business);
// - L_placement: over present panels, the squared quaternion distance taken as
//   the smaller of |p - q| and |p + q| (q and -q are one rotation), plus the
//   squared error of the standardized universal translation;
// - L_presence: BCE of each slot's presence logit; L_rows: BCE of each row's
//   "real edge" logit over the rows of present panels.
// Every term is a sum over garments divided by a constant (LossScale: the mean
// counts of the training set times the batch size), so that the loss of a batch
// is the mean of its garments' losses and data-parallel shards of a batch give
// the gradient of the whole batch.
//
//   nt::nn::ShapeTargets targets = nt::nn::make_targets(batch_patterns, stats);
//   nt::nn::ShapeLosses l = nt::nn::shape_losses(model->forward(points), targets, epoch);
//   l.total.backward();

#include "nn/models.hpp"
#include "nn/pattern_tensor.hpp"
#include "nn/standardization.hpp"

#include <torch/torch.h>

#include <optional>
#include <vector>

namespace nt::nn {

// Per-garment normalisers of the losses (see above).
struct LossScale {
  double rows = 1;    // real edge rows per garment
  double panels = 1;  // present panels per garment
  static LossScale of(const std::vector<PatternTensors>& training_patterns);
};

// A batch of ground-truth patterns, standardized.
struct ShapeTargets {
  torch::Tensor edges;        // [B, P, E, 4], padding rows standardized zeros (masked out of the loss)
  torch::Tensor placement;    // [B, P, 7], canonical quaternion sign; absent classes = standardized zeros
  torch::Tensor edge_counts;  // [B, P] int64
  torch::Tensor present;      // [B, P] 1 where the class is in the pattern
  torch::Tensor real_rows;    // [B, P, E] 1 for the real edge rows
  torch::Tensor placement_min, placement_range;  // [7]: to take quaternions back to their own units
  std::vector<torch::Tensor> stitches;           // per garment [S, 4] (slot_a, edge_a, slot_b, edge_b)
  LossScale scale;
};

// `scale`: the training set's (what training passes); by default the patterns' own.
ShapeTargets make_targets(const std::vector<PatternTensors>& patterns, const Standardization& stats,
                          torch::Dtype dtype = torch::kFloat32, const std::optional<LossScale>& scale = std::nullopt);

// Squared error of the 4 edge features over the real rows, / (4 * scale.rows * B).
torch::Tensor edge_loss(const torch::Tensor& predicted_edges, const ShapeTargets& targets);
// For each panel with >= 3 true edges, s = sum of its first (true count) predicted
// edge vectors; sum of |s|^2 over those panels / (scale.panels * B).
torch::Tensor loop_loss(const torch::Tensor& predicted_edges, const ShapeTargets& targets);
// Sign-invariant quaternion distance^2 (in quaternion units) + translation squared
// error (standardized), over present panels, / (scale.panels * B).
torch::Tensor placement_loss(const torch::Tensor& predicted_placement, const ShapeTargets& targets);
// BCE of the presence logits [B, P] (/ (P * B)) and of the row logits [B, P, E] over
// present panels (/ (E * scale.panels * B)).
torch::Tensor presence_loss(const torch::Tensor& presence_logits, const ShapeTargets& targets);
torch::Tensor rows_loss(const torch::Tensor& row_logits, const ShapeTargets& targets);

struct StitchTagLosses {
  torch::Tensor similarity;  // sum over stitches of |t_a - t_b|^2, mean over garments
  torch::Tensor
      separation;  // sum over non-stitched pairs of stitched edges of max(0, delta - |t_i - t_j|^2), mean over garments
  torch::Tensor free_class;  // BCE of the stitched logit over the real edges
};
// predicted_edges [B, P, E, 8]: features 4..6 are the tag, 7 the stitched logit.
StitchTagLosses stitch_tag_losses(const torch::Tensor& predicted_edges, const ShapeTargets& targets,
                                  double delta = 0.3);

struct ShapeLossOptions {
  int tag_losses_from_epoch = 40;  // the tag losses join from this (0-based) epoch on
  double separation_delta = 0.3;
};

struct ShapeLosses {
  torch::Tensor total, edge, loop, placement, presence, rows;
  StitchTagLosses tags;  // defined for 8-feature edge outputs from tag_losses_from_epoch on
};

ShapeLosses shape_losses(const ShapePrediction& prediction, const ShapeTargets& targets, int epoch = 0,
                         const ShapeLossOptions& options = {});

}  // namespace nt::nn
