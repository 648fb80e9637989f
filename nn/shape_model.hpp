// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Either shape model (NeuralTailor or the LSTM baseline) behind one handle, for
// the code that trains, evaluates and runs them alike.

#include "nn/model_file.hpp"
#include "nn/models.hpp"

#include <filesystem>
#include <string>

namespace nt::nn {

class ShapeModel {
 public:
  ShapeModel() = default;
  explicit ShapeModel(NeuralTailor m) : neuraltailor_(std::move(m)) {}
  explicit ShapeModel(LstmBaseline m) : baseline_(std::move(m)) {}

  // The model in `folder` (model_architecture() says which kind), with its info.
  static ShapeModel load(const std::filesystem::path& folder, ShapeModelInfo* info = nullptr);
  void save(const std::filesystem::path& folder, const ShapeModelInfo& info);

  // The forward passes read the model only (training mode, if wanted, is set
  // through module()), so threads may share one model for inference.
  // `decoded` (bool [B, P], optional): only these slots' edge sequences are
  // decoded, the others read as absent (PanelDecoderImpl::forward).
  ShapePrediction forward(const torch::Tensor& points, const torch::Tensor& decoded = {}) const;
  // forward in two steps: panel codes (and attention, NeuralTailor only), then edges and placement.
  std::pair<torch::Tensor, torch::Tensor> encode(const torch::Tensor& points) const;
  ShapePrediction decode(const torch::Tensor& codes, const torch::Tensor& decoded = {}) const;
  torch::Tensor presence(const torch::Tensor& codes) const;  // presence logits [B, P], without decoding
  torch::Tensor point_features(const torch::Tensor& points) const;  // the encoder's, [B, N, features]
  int64_t point_feature_size() const;
  torch::nn::Module& module();
  std::string architecture() const { return neuraltailor_ ? "neuraltailor" : "lstm_baseline"; }
  int64_t edge_features() const;
  int64_t code_size() const;  // the panel code the decoder takes
  explicit operator bool() const { return neuraltailor_ || baseline_; }

 private:
  NeuralTailor neuraltailor_{nullptr};
  LstmBaseline baseline_{nullptr};
};

}  // namespace nt::nn
