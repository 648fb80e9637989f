// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Dynamic EdgeConv (Wang et al. 2019): each point's k nearest neighbours are
// found in the layer's input feature space (the point itself among them), each
// neighbour sends h([x_i, x_j - x_i]) and the point keeps the max per channel.
//
//   nt::nn::EdgeConv conv(nt::nn::EdgeConvOptions{});   // 3 -> 150, k = 5
//   torch::Tensor features = conv->forward(points);      // [B, N, 3] -> [B, N, 150]

#include "nn/modules.hpp"
#include "nn/options.hpp"

#include <torch/torch.h>

namespace nt::nn {

// Indices [rows, k] (into the N points of `points`) of the k nearest points,
// squared Euclidean distance, of each of `queries` [rows, C] among `points` [N, C].
// Not differentiable (the graph is data, not a function of the weights).
torch::Tensor nearest_neighbours(const torch::Tensor& queries, const torch::Tensor& points, int64_t k);
// The same for `points` [N, C] among themselves, in about half the products:
// each distance serves both its points.
// Runs on torch's threads; the result does not depend on how many.
torch::Tensor nearest_neighbours(const torch::Tensor& points, int64_t k);

class EdgeConvImpl : public torch::nn::Module {
 public:
  explicit EdgeConvImpl(const EdgeConvOptions& options);
  // x [B, N, in] -> [B, N, out], by options.efficient's path.
  torch::Tensor forward(const torch::Tensor& x);
  // Gathers the B * N * k edge features [x_i, x_j - x_i] and runs h on them.
  torch::Tensor forward_direct(const torch::Tensor& x);
  // Splits h's first Linear: W [x_i, x_j - x_i] = (W_a - W_b) x_i + W_b x_j, so it
  // runs on the N points and is gathered afterwards; the later layers run per edge.
  // Without gradients, blocks of points run concurrently.
  torch::Tensor forward_efficient(const torch::Tensor& x);
  const EdgeConvOptions& options() const { return options_; }

 private:
  EdgeConvOptions options_;
  Mlp message_{nullptr};
};
TORCH_MODULE(EdgeConv);

}  // namespace nt::nn
