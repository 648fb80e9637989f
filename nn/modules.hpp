// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The building blocks of the shape and stitch models (torch::nn style modules,
// sizes from nn/options.hpp). No ReLU or BatchNorm follows the last Linear of
// any MLP: attention scores and the stitch logit are unconstrained scores.
//
//   nt::nn::AttentionPooling pool(153, 23, std::vector<int64_t>{153, 153}, 250);
//   auto [codes, weights] = pool->forward(point_features);   // [B,P,250], [B,N,P]

#include "nn/options.hpp"

#include <torch/torch.h>

#include <functional>
#include <utility>
#include <vector>

namespace nt::nn {

// Linear layers sizes[0] -> sizes[1] -> ... with ReLU between them, none after the last.
class MlpImpl : public torch::nn::Module {
 public:
  explicit MlpImpl(std::vector<int64_t> sizes);
  torch::Tensor forward(const torch::Tensor& x);
  // The layers after the first, applied to the first layer's pre-activation,
  // which it overwrites (pass a temporary).
  torch::Tensor forward_after_first(torch::Tensor first_pre_activation);
  torch::nn::Linear& layer(std::size_t i) { return layers_.at(i); }
  std::size_t layer_count() const { return layers_.size(); }
  int64_t out_features() const { return sizes_.back(); }

 private:
  std::vector<int64_t> sizes_;
  std::vector<torch::nn::Linear> layers_;
};
TORCH_MODULE(Mlp);

// Per-point MLP features -> hidden... -> P scores, SparseMax over the P scores of
// each point; panel code p = mean over points of (w_p * f), then Linear features -> code.
class AttentionPoolingImpl : public torch::nn::Module {
 public:
  AttentionPoolingImpl(int64_t features, int64_t panel_classes, std::vector<int64_t> hidden, int64_t code);
  // features [B, N, F] -> {panel codes [B, P, code], attention weights [B, N, P]}
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& features);

 private:
  Mlp scores_{nullptr};
  torch::nn::Linear to_code_{nullptr};
};
TORCH_MODULE(AttentionPooling);

struct PanelOutput {
  torch::Tensor edges;      // [M, max_edges, edge_features]
  torch::Tensor rows;       // [M, max_edges] logits: the row is a real edge
  torch::Tensor presence;   // [M] logits: the panel exists
  torch::Tensor placement;  // [M, 7]
};

// One panel code -> edge sequence (LSTM fed the code at every step, zero
// initial state, Linear per step to the edge features and a row logit), and
// from the code itself the placement and a presence logit (Linear each).
//
// With `decoded` (bool [M]) only those codes run through the LSTM, the part
// that costs: the others get edges 0 and row logits kUndecodedRowLogit (all
// padding). Their presence and placement are computed as always. Absent panels
// have no edges to read and no edge loss, so training (decoded = the target's
// presence) and inference (decoded = the read-out's presence decision) give
// the same result for the decoded panels as decoding all.
class PanelDecoderImpl : public torch::nn::Module {
 public:
  static constexpr double kUndecodedRowLogit = -30;
  explicit PanelDecoderImpl(const PanelDecoderOptions& options);
  PanelOutput forward(const torch::Tensor& codes, const torch::Tensor& decoded = {});  // codes [M, code]
  torch::Tensor presence(const torch::Tensor& codes);                                  // logits [M]
  const PanelDecoderOptions& options() const { return options_; }

 private:
  PanelDecoderOptions options_;
  torch::nn::LSTM lstm_{nullptr};
  torch::nn::Linear to_edge_{nullptr};       // hidden -> edge_features + 1 (the row logit)
  torch::nn::Linear to_placement_{nullptr};  // code -> 7
  torch::nn::Linear to_presence_{nullptr};   // code -> 1
};
TORCH_MODULE(PanelDecoder);

// Edge pair features [..., 16] -> stitch logit [...]; sigmoid gives the probability.
class StitchMlpImpl : public torch::nn::Module {
 public:
  explicit StitchMlpImpl(const StitchMlpOptions& options = {});
  torch::Tensor forward(const torch::Tensor& pairs);  // logits
  torch::Tensor probability(const torch::Tensor& pairs) { return torch::sigmoid(forward(pairs)); }
  const StitchMlpOptions& options() const { return options_; }

 private:
  StitchMlpOptions options_;
  Mlp mlp_{nullptr};
};
TORCH_MODULE(StitchMlp);

// Applies `fn` to row blocks of x (dim 0), concurrently when no gradient is
// recorded (see for_each_item); the same result as fn(x) for a row-wise fn.
torch::Tensor map_row_blocks(const torch::Tensor& x, const std::function<torch::Tensor(const torch::Tensor&)>& fn);

}  // namespace nt::nn
