#include "nn/losses.hpp"

namespace nt::nn {

ShapeTargets make_targets(const std::vector<PatternTensors>& patterns, const Standardization& stats, torch::Dtype dtype) {
  std::vector<torch::Tensor> edges, placement, counts;
  ShapeTargets t;
  for (const PatternTensors& p : patterns) {
    edges.push_back(stats.standardize_edges(p.edges.to(torch::kFloat64)));
    // An absent class is all zero in standardized space: min-max scaling would
    // otherwise put its zeros far outside [0, 1] (e.g. at -105 for a height).
    const torch::Tensor present = (p.edge_counts > 0).to(torch::kFloat64).unsqueeze(-1);
    placement.push_back(stats.standardize_placement(p.placement.to(torch::kFloat64)) * present);
    counts.push_back(p.edge_counts);
    t.stitches.push_back(p.stitches.defined() ? p.stitches : torch::zeros({0, 4}, torch::kInt64));
  }
  t.edges = torch::stack(edges).to(dtype);
  t.placement = torch::stack(placement).to(dtype);
  t.edge_counts = torch::stack(counts);
  return t;
}

torch::Tensor edge_loss(const torch::Tensor& predicted_edges, const torch::Tensor& target_edges) {
  return torch::mse_loss(predicted_edges.narrow(-1, 0, 4), target_edges);
}

torch::Tensor loop_loss(const torch::Tensor& predicted_edges, const torch::Tensor& edge_counts) {
  const int64_t e = predicted_edges.size(-2);
  const torch::Tensor counts = edge_counts.to(predicted_edges.device());
  const torch::Tensor real = (torch::arange(e, counts.options()) < counts.unsqueeze(-1)).to(predicted_edges.dtype());
  const torch::Tensor end = (predicted_edges.narrow(-1, 0, 2) * real.unsqueeze(-1)).sum(-2);  // [B, P, 2]
  const torch::Tensor panels = (counts >= 3).to(predicted_edges.dtype());
  const torch::Tensor n = panels.sum();
  if (n.item<double>() == 0) return (predicted_edges.sum() * 0);  // keeps the graph
  return (end.pow(2).sum(-1) * panels).sum() / n;
}

torch::Tensor placement_loss(const torch::Tensor& predicted, const torch::Tensor& target) {
  return torch::mse_loss(predicted.narrow(-1, 0, 4), target.narrow(-1, 0, 4)) +
         torch::mse_loss(predicted.narrow(-1, 4, 3), target.narrow(-1, 4, 3));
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
  l.edge = edge_loss(prediction.edges, targets.edges);
  l.loop = loop_loss(prediction.edges, targets.edge_counts);
  l.placement = placement_loss(prediction.placement, targets.placement);
  l.total = l.edge + l.loop + l.placement;
  if (prediction.edges.size(-1) >= 8 && epoch >= options.tag_losses_from_epoch) {
    l.tags = stitch_tag_losses(prediction.edges, targets, options.separation_delta);
    l.total = l.total + l.tags.similarity + l.tags.separation + l.tags.free_class;
  }
  return l;
}

}  // namespace nt::nn
