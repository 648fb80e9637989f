#include "garment/validate.hpp"
#include "nn/pattern_tensor.hpp"
#include "pipeline/registry.hpp"
#include "stages/nn/model_option.hpp"

#include <algorithm>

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
    std::vector<Packet*> one{&packet};
    decode(one);
  }

  // All codes through the decoder as one batch; a packet whose codes or
  // pattern are wrong fails alone (BatchError), the others go on.
  void run(std::vector<Packet>& batch) override {
    std::vector<Packet*> all;
    for (auto& p : batch) all.push_back(&p);
    decode(all);
  }

  void decode(const std::vector<Packet*>& packets) const {
    const LoadedModels& m = model_.get();
    const int64_t code = const_cast<nn::ShapeModel&>(m.shape).code_size(), classes = int64_t(m.shape_info.classes.size());
    std::vector<std::string> errors(packets.size());
    std::vector<torch::Tensor> codes;
    std::vector<size_t> good;
    for (size_t i = 0; i < packets.size(); ++i) {
      const Packet& packet = *packets[i];
      if (packet.codes.cols() != code || packet.codes.rows() != classes) {
        errors[i] = packet.source.string() + ": the codes are " + std::to_string(packet.codes.rows()) + " x " +
                    std::to_string(packet.codes.cols()) + " but " + model_.folder.string() + " decodes " +
                    std::to_string(classes) + " x " + std::to_string(code) +
                    ": nn.encode and nn.decode_panels must use the same model";
        continue;
      }
      Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c = packet.codes;
      codes.push_back(torch::from_blob(c.data(), {c.rows(), c.cols()}, torch::kFloat32).clone());
      good.push_back(i);
    }
    if (!good.empty()) {
      torch::NoGradGuard no_grad;
      const nn::ShapePrediction p = const_cast<nn::ShapeModel&>(m.shape).decode(torch::stack(codes));
      nn::PredictionReading reading;
      reading.closure_tolerance_cm = closure_cm_;
      reading.padding_tolerance = padding_tolerance_;
      for (size_t k = 0; k < good.size(); ++k) {
        Packet& packet = *packets[good[k]];
        try {
          nn::PredictedPattern predicted = nn::pattern_from_prediction(p.edges[int64_t(k)], p.placement[int64_t(k)],
                                                                       m.shape_info.stats, m.shape_info.classes, reading);
          predicted.pattern.name = packet.source.stem().string();
          validate(predicted.pattern, packet.source.string() + " (predicted)");
          for (const auto& panel : predicted.open_loops)
            packet.warnings.push_back("panel " + panel + " did not close; an edge was added");
          packet.pattern = std::move(predicted.pattern);
        } catch (const std::exception& e) {
          errors[good[k]] = e.what();
        }
      }
    }
    const bool failed = std::any_of(errors.begin(), errors.end(), [](const std::string& e) { return !e.empty(); });
    if (!failed) return;
    if (packets.size() == 1) throw StageError(errors[0]);
    throw BatchError(errors);
  }
};

NT_REGISTER_STAGE(DecodePanels, "nn.decode_panels", "Panel codes -> panels (edges, curvature) and their 3D placement");

}  // namespace nt
