// SPDX-License-Identifier: BSD-3-Clause
#include "nn/predict.hpp"

namespace nt::nn {

GarmentOutput garment_output(const ShapePrediction& p, int64_t b) {
  return {p.edges[b], p.rows[b], p.presence[b], p.placement[b]};
}

ShapePrediction decode_present(const ShapeModel& model, const torch::Tensor& codes, const PresenceGroups& groups,
                               const PredictionReading& reading) {
  const torch::Tensor presence = model.presence(codes);  // [B, P]
  torch::Tensor decoded = torch::zeros(presence.sizes(), torch::kBool);
  for (int64_t b = 0; b < presence.size(0); ++b) {
    const std::vector<bool> present = present_slots(presence[b], groups, reading.presence_threshold);
    for (size_t s = 0; s < present.size(); ++s)
      if (present[s]) decoded[b][int64_t(s)] = true;
  }
  ShapePrediction out = model.decode(codes, decoded);
  out.presence = presence;  // the logits the slots were chosen by, so that the read-out takes the same ones
  return out;
}

std::vector<Prediction> predict_patterns(ShapeModel& model, const ShapeModelInfo& info,
                                         const std::vector<torch::Tensor>& clouds, int batch,
                                         const PredictionReading& reading) {
  torch::NoGradGuard no_grad;
  model.module().eval();
  std::vector<Prediction> out;
  for (size_t i = 0; i < clouds.size(); i += size_t(batch)) {
    std::vector<torch::Tensor> chunk(clouds.begin() + long(i),
                                     clouds.begin() + long(std::min(clouds.size(), i + size_t(batch))));
    const torch::Tensor points = info.stats.standardize_points(torch::stack(chunk).to(torch::kFloat32));
    auto [codes, attention] = model.encode(points);
    ShapePrediction p = decode_present(model, codes, info.presence_groups, reading);
    p.attention = attention;
    for (size_t b = 0; b < chunk.size(); ++b) {
      Prediction pr;
      pr.pattern =
          pattern_from_prediction(garment_output(p, long(b)), info.stats, info.classes, info.presence_groups, reading);
      if (p.attention.defined()) pr.attention = p.attention[long(b)];
      out.push_back(std::move(pr));
    }
  }
  return out;
}

}  // namespace nt::nn
