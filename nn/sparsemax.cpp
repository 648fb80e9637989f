// SPDX-License-Identifier: BSD-3-Clause
#include "nn/sparsemax.hpp"

namespace nt::nn {

torch::Tensor SparseMaxFunction::forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& scores) {
  const int64_t n = scores.size(-1);
  // SparseMax is shift-invariant; removing the max keeps the cumulative sums small.
  const torch::Tensor z = scores - std::get<0>(scores.max(-1, /*keepdim=*/true));
  const torch::Tensor sorted = std::get<0>(z.sort(-1, /*descending=*/true));
  const torch::Tensor cumulative = sorted.cumsum(-1);
  const torch::Tensor rank = torch::arange(1, n + 1, z.options());
  // The support is the prefix of sorted scores with 1 + k z_(k) > sum_{j <= k} z_(j).
  const torch::Tensor in_support = (1 + rank * sorted) > cumulative;
  const torch::Tensor support = in_support.sum(-1, /*keepdim=*/true);  // >= 1: the max always qualifies
  const torch::Tensor tau = (cumulative.gather(-1, support - 1) - 1) / support.to(z.scalar_type());
  torch::Tensor p = (z - tau).clamp_min(0);
  ctx->save_for_backward({p});
  return p;
}

torch::autograd::variable_list SparseMaxFunction::backward(torch::autograd::AutogradContext* ctx,
                                                           torch::autograd::variable_list grad_outputs) {
  const torch::Tensor p = ctx->get_saved_variables()[0];
  const torch::Tensor& g = grad_outputs[0];
  const torch::Tensor s = (p > 0).to(g.scalar_type());
  const torch::Tensor mean_on_support = (g * s).sum(-1, true) / s.sum(-1, true);
  return {s * (g - mean_on_support)};
}

torch::Tensor sparsemax(const torch::Tensor& scores) { return SparseMaxFunction::apply(scores); }

}  // namespace nt::nn
