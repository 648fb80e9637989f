// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// SparseMax (Martins & Astudillo 2016): the Euclidean projection of a score
// vector onto the probability simplex. Like softmax its outputs are >= 0 and
// sum to 1, but low scores get exactly 0, so each point attends to few panels.
//
//   torch::Tensor w = nt::nn::sparsemax(scores);   // over the last dimension

#include <torch/torch.h>

namespace nt::nn {

// Exact forward (sort-based threshold) and backward over the last dimension:
// p = max(z - tau, 0); dL/dz = s * (g - sum(s * g) / sum(s)), s = [p > 0].
class SparseMaxFunction : public torch::autograd::Function<SparseMaxFunction> {
 public:
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& scores);
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grad_outputs);
};

torch::Tensor sparsemax(const torch::Tensor& scores);

}  // namespace nt::nn
