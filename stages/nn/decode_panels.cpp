#include "garment/validate.hpp"
#include "nn/pattern_tensor.hpp"
#include "pipeline/registry.hpp"
#include "stages/nn/model_option.hpp"

namespace nt {

class DecodePanels : public Stage {
  ModelOption model_;
  double closure_cm_ = 3.0, padding_tolerance_ = 0.1;

  void declare(Params& p) override {
    model_.declare(p);
    p.add("closure_cm", &closure_cm_, 3.0, "A panel loop ending farther than this from its start gets a closing edge, cm").min(0);
    p.add("padding_tolerance", &padding_tolerance_, 0.1,
          "A predicted edge row within this of the padding row (standardized units) is padding; fewer than 3 "
          "real rows: no panel (the model's card gives the value tuned for it)")
        .min(0);
  }
  void prepare() override { model_.get(); }
  Needs needs() const override { return Data::Codes; }
  Data provides() const override { return Data::Panels; }

  void run(Packet& packet) override {
    const LoadedModels& m = model_.get();
    const int64_t code = const_cast<nn::ShapeModel&>(m.shape).code_size(), classes = int64_t(m.shape_info.classes.size());
    if (packet.codes.cols() != code || packet.codes.rows() != classes)
      throw StageError(packet.source.string() + ": the codes are " + std::to_string(packet.codes.rows()) + " x " +
                       std::to_string(packet.codes.cols()) + " but " + model_.folder.string() + " decodes " +
                       std::to_string(classes) + " x " + std::to_string(code) +
                       ": nn.encode and nn.decode_panels must use the same model");
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> codes = packet.codes;
    const torch::Tensor c = torch::from_blob(codes.data(), {1, codes.rows(), codes.cols()}, torch::kFloat32);
    torch::NoGradGuard no_grad;
    const nn::ShapePrediction p = const_cast<nn::ShapeModel&>(m.shape).decode(c);
    nn::PredictionReading reading;
    reading.closure_tolerance_cm = closure_cm_;
    reading.padding_tolerance = padding_tolerance_;
    nn::PredictedPattern predicted =
        nn::pattern_from_prediction(p.edges[0], p.placement[0], m.shape_info.stats, m.shape_info.classes, reading);
    for (const auto& panel : predicted.open_loops)
      packet.warnings.push_back("panel " + panel + " did not close; an edge was added");
    predicted.pattern.name = packet.source.stem().string();
    validate(predicted.pattern, packet.source.string() + " (predicted)");
    packet.pattern = std::move(predicted.pattern);
  }
};

NT_REGISTER_STAGE(DecodePanels, "nn.decode_panels", "Panel codes -> panels (edges, curvature) and their 3D placement");

}  // namespace nt
