// SPDX-License-Identifier: BSD-3-Clause
#include "garment/validate.hpp"
#include "nn/predict.hpp"
#include "pipeline/registry.hpp"
#include "stages/nn/model_option.hpp"

#include <algorithm>
#include <cstdio>

namespace nt {

class DecodePanels : public Stage {
  ModelOption model_;
  nn::PredictionReading reading_;

  void declare(Params& p) override {
    model_.declare(p);
    const nn::PredictionReading defaults;  // the read-out's defaults live with it
    p.add("closure_cm", &reading_.closure_tolerance_cm, defaults.closure_tolerance_cm,
          "A panel loop ending farther than this from its start gets a closing edge, cm")
        .min(0);
    p.add("presence_threshold", &reading_.presence_threshold, defaults.presence_threshold,
          "A panel exists where the mean presence probability of its group (sleeve pieces, left and right "
          "halves, ...) is above this")
        .range(0, 1);
    p.add("straight_tolerance", &reading_.straight_tolerance, defaults.straight_tolerance,
          "An edge whose control point lies within this (relative to the edge length) of the line is straight")
        .min(0);
    p.add("front_split_ratio", &reading_.front_split_ratio, defaults.front_split_ratio,
          "A front (top_front) narrower than this share of the back's width is one of two halves: its mirror image "
          "is added as top_front_left where that is missing; one as wide or wider is whole, and a top_front_left is "
          "dropped (0: the presence logits alone decide)")
        .range(0, 1);
  }
  void prepare() override { model_.get(); }
  Needs needs() const override { return Data::Codes; }
  Data provides() const override { return Data::Panels; }

  void run(Packet& packet) const override {
    std::vector<Packet*> one{&packet};
    decode(one);
  }

  // All codes through the decoder as one batch; a packet whose codes or
  // pattern are wrong fails alone (BatchError), the others go on.
  void run(std::vector<Packet>& batch) const override {
    std::vector<Packet*> all;
    for (auto& p : batch) all.push_back(&p);
    decode(all);
  }

  void decode(const std::vector<Packet*>& packets) const {
    const LoadedModels& m = model_.get();
    const int64_t code = m.shape.code_size(), classes = int64_t(m.shape_info.classes.size());
    std::vector<std::string> errors(packets.size());
    std::vector<torch::Tensor> codes;
    std::vector<size_t> good;
    for (size_t i = 0; i < packets.size(); ++i) {
      const Packet& packet = *packets[i];
      if (packet.codes.cols() != code || packet.codes.rows() != classes) {
        errors[i] = "the codes are " + std::to_string(packet.codes.rows()) + " x " +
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
      const nn::ShapePrediction p = without_torch_trace(
          [&] { return nn::decode_present(m.shape, torch::stack(codes), m.shape_info.presence_groups, reading_); });
      for (size_t k = 0; k < good.size(); ++k) {
        Packet& packet = *packets[good[k]];
        try {
          nn::PredictedPattern predicted =
              nn::pattern_from_prediction(nn::garment_output(p, int64_t(k)), m.shape_info.stats, m.shape_info.classes,
                                          m.shape_info.presence_groups, reading_);
          predicted.pattern.name = packet.source.stem().string();
          if (predicted.pattern.panels.empty()) {
            char threshold[32];
            std::snprintf(threshold, sizeof threshold, "%g", reading_.presence_threshold);
            throw StageError(std::string("the model is sure of no panel (no panel group's presence "
                                         "probability is above presence_threshold ") +
                             threshold + "); is this a garment of a type it was trained on?");
          }
          validate(predicted.pattern, "the predicted pattern");
          if (!predicted.front_halves.empty())
            packet.warnings.push_back({name(), "front halves: " + predicted.front_halves});
          for (const auto& panel : predicted.open_loops)
            packet.warnings.push_back({name(), "panel " + panel + " did not close; an edge was added"});
          packet.open_loops = predicted.open_loops;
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
