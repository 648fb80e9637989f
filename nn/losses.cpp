// SPDX-License-Identifier: BSD-3-Clause
#include "nn/losses.hpp"

#include <algorithm>

namespace nt::nn {

LossScale LossScale::of(const std::vector<PatternTensors>& patterns) {
  LossScale s;
  if (patterns.empty()) return s;
  double rows = 0, panels = 0;
  for (const PatternTensors& p : patterns) {
    rows += p.edge_counts.sum().item<double>();
    panels += (p.edge_counts > 0).sum().item<double>();
  }
  s.rows = std::max(1.0, rows / double(patterns.size()));
  s.panels = std::max(1.0, panels / double(patterns.size()));
  return s;
}

ShapeTargets make_targets(const std::vector<PatternTensors>& patterns, const Standardization& stats, torch::Dtype dtype,
                          const std::optional<LossScale>& scale) {
  std::vector<torch::Tensor> edges, placement, counts;
  ShapeTargets t;
  for (const PatternTensors& p : patterns) {
    edges.push_back(stats.standardize_edges(p.edges.to(torch::kFloat64)));
    // An absent class is all zero in standardized space: min-max scaling would
    // otherwise put its zeros far outside [0, 1] (e.g. at -105 for a height).
    const torch::Tensor present = (p.edge_counts > 0).to(torch::kFloat64).unsqueeze(-1);
    placement.push_back(stats.standardize_placement(stats.canonical_placement(p.placement.to(torch::kFloat64))) *
                        present);
    counts.push_back(p.edge_counts);
    t.stitches.push_back(p.stitches.defined() ? p.stitches : torch::zeros({0, 4}, torch::kInt64));
  }
  t.edges = torch::stack(edges).to(dtype);
  t.placement = torch::stack(placement).to(dtype);
  t.edge_counts = torch::stack(counts);
  t.present = (t.edge_counts > 0).to(dtype);
  const int64_t e = t.edges.size(2);
  t.real_rows = (torch::arange(e, t.edge_counts.options()) < t.edge_counts.unsqueeze(-1)).to(dtype);
  t.placement_min =
      torch::tensor(std::vector<double>(stats.placement_min.begin(), stats.placement_min.end())).to(dtype);
  t.placement_range =
      torch::tensor(std::vector<double>(stats.placement_range.begin(), stats.placement_range.end())).to(dtype);
  t.scale = scale ? *scale : LossScale::of(patterns);
  return t;
}

namespace {
double batch_size(const ShapeTargets& t) { return double(t.edge_counts.size(0)); }
}  // namespace

torch::Tensor edge_loss(const torch::Tensor& predicted_edges, const ShapeTargets& t) {
  const torch::Tensor squared = (predicted_edges.narrow(-1, 0, 4) - t.edges).pow(2).sum(-1);  // [B, P, E]
  return (squared * t.real_rows).sum() / (4 * t.scale.rows * batch_size(t));
}

torch::Tensor loop_loss(const torch::Tensor& predicted_edges, const ShapeTargets& t) {
  const torch::Tensor end = (predicted_edges.narrow(-1, 0, 2) * t.real_rows.unsqueeze(-1)).sum(-2);  // [B, P, 2]
  const torch::Tensor panels = (t.edge_counts >= 3).to(predicted_edges.dtype());
  return (end.pow(2).sum(-1) * panels).sum() / (t.scale.panels * batch_size(t));
}

torch::Tensor placement_loss(const torch::Tensor& predicted, const ShapeTargets& t) {
  const torch::Tensor range = t.placement_range.narrow(0, 0, 4), low = t.placement_min.narrow(0, 0, 4);
  const torch::Tensor q = predicted.narrow(-1, 0, 4) * range + low, target = t.placement.narrow(-1, 0, 4) * range + low;
  const torch::Tensor same = (q - target).pow(2).sum(-1), opposite = (q + target).pow(2).sum(-1);
  const torch::Tensor rotation = torch::minimum(same, opposite);  // [B, P]
  const torch::Tensor translation = (predicted.narrow(-1, 4, 3) - t.placement.narrow(-1, 4, 3)).pow(2).sum(-1);
  return ((rotation + translation) * t.present).sum() / (t.scale.panels * batch_size(t));
}

torch::Tensor presence_loss(const torch::Tensor& logits, const ShapeTargets& t) {
  return torch::binary_cross_entropy_with_logits(logits, t.present, {}, {}, at::Reduction::Sum) /
         (double(t.present.size(1)) * batch_size(t));
}

torch::Tensor rows_loss(const torch::Tensor& logits, const ShapeTargets& t) {
  const torch::Tensor bce = torch::binary_cross_entropy_with_logits(logits, t.real_rows, {}, {}, at::Reduction::None);
  return (bce * t.present.unsqueeze(-1)).sum() / (double(logits.size(-1)) * t.scale.panels * batch_size(t));
}

StitchTagLosses stitch_tag_losses(const torch::Tensor& predicted_edges, const ShapeTargets& targets, double delta) {
  const int64_t b = predicted_edges.size(0), p = predicted_edges.size(1), e = predicted_edges.size(2);
  const torch::Tensor tags = predicted_edges.narrow(-1, 4, 3).reshape({b, p * e, 3});
  const torch::Tensor logits = predicted_edges.select(-1, 7).reshape({b, p * e});
  const auto float_options = predicted_edges.options();
  torch::Tensor similarity = torch::zeros({}, float_options), separation = torch::zeros({}, float_options);
  torch::Tensor stitched = torch::zeros({b, p * e}, float_options);
  for (int64_t g = 0; g < b; ++g) {
    const torch::Tensor s = targets.stitches[static_cast<std::size_t>(g)].to(torch::kInt64);
    if (s.size(0) == 0) continue;
    const torch::Tensor a = s.select(1, 0) * e + s.select(1, 1), c = s.select(1, 2) * e + s.select(1, 3);
    const torch::Tensor tg = tags[g];
    similarity = similarity + (tg.index_select(0, a) - tg.index_select(0, c)).pow(2).sum();
    // Separation among the edges that take part in a stitch, except the stitched pairs themselves.
    const torch::Tensor members = torch::cat({a, c});
    const int64_t m = members.size(0);
    const torch::Tensor t_m = tg.index_select(0, members);
    const torch::Tensor distance = (t_m.unsqueeze(0) - t_m.unsqueeze(1)).pow(2).sum(-1);  // [m, m]
    torch::Tensor keep = torch::ones({m, m}, torch::kBool).triu(1);
    const int64_t k = a.size(0);
    const torch::Tensor i = torch::arange(k);
    keep.index_put_({i, i + k}, false);  // member i and i + k form stitch i
    separation = separation + torch::relu(delta - distance).masked_select(keep.to(distance.device())).sum();
    stitched[g].index_fill_(0, members.to(stitched.device()), 1.0);
  }
  const torch::Tensor real =
      (torch::arange(e).unsqueeze(0).unsqueeze(0) < targets.edge_counts.unsqueeze(-1)).reshape({b, p * e});
  StitchTagLosses out;
  out.similarity = similarity / static_cast<double>(b);
  out.separation = separation / static_cast<double>(b);
  out.free_class = torch::binary_cross_entropy_with_logits(logits.masked_select(real), stitched.masked_select(real));
  return out;
}

ShapeLosses shape_losses(const ShapePrediction& prediction, const ShapeTargets& targets, int epoch,
                         const ShapeLossOptions& options) {
  ShapeLosses l;
  l.edge = edge_loss(prediction.edges, targets);
  l.loop = loop_loss(prediction.edges, targets);
  l.placement = placement_loss(prediction.placement, targets);
  l.presence = presence_loss(prediction.presence, targets);
  l.rows = rows_loss(prediction.rows, targets);
  l.total = l.edge + l.loop + l.placement + l.presence + l.rows;
  if (prediction.edges.size(-1) >= 8 && epoch >= options.tag_losses_from_epoch) {
    l.tags = stitch_tag_losses(prediction.edges, targets, options.separation_delta);
    l.total = l.total + l.tags.similarity + l.tags.separation + l.tags.free_class;
  }
  return l;
}

}  // namespace nt::nn
