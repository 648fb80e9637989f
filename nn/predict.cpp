// SPDX-License-Identifier: BSD-3-Clause
#include "nn/predict.hpp"

namespace nt::nn {

GarmentOutput garment_output(const ShapePrediction& p, int64_t b) {
  return {p.edges[b], p.rows[b], p.presence[b], p.placement[b]};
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
    const ShapePrediction p = model.forward(info.stats.standardize_points(torch::stack(chunk).to(torch::kFloat32)));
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
