#include "nn/predict.hpp"

namespace nt::nn {

std::vector<Prediction> predict_patterns(ShapeModel& model, const ShapeModelInfo& info,
                                         const std::vector<torch::Tensor>& clouds, int batch,
                                         const PredictionReading& reading) {
  torch::NoGradGuard no_grad;
  model.module().eval();
  std::vector<Prediction> out;
  for (size_t i = 0; i < clouds.size(); i += size_t(batch)) {
    std::vector<torch::Tensor> chunk(clouds.begin() + long(i), clouds.begin() + long(std::min(clouds.size(), i + size_t(batch))));
    const ShapePrediction p = model.forward(info.stats.standardize_points(torch::stack(chunk).to(torch::kFloat32)));
    for (size_t b = 0; b < chunk.size(); ++b) {
      Prediction pr;
      pr.pattern = pattern_from_prediction(p.edges[long(b)], p.placement[long(b)], info.stats, info.classes, reading);
      if (p.attention.defined()) pr.attention = p.attention[long(b)];
      out.push_back(std::move(pr));
    }
  }
  return out;
}

}  // namespace nt::nn
