// SPDX-License-Identifier: BSD-3-Clause
#include "nn/shape_model.hpp"

#include <stdexcept>

namespace nt::nn {

ShapeModel ShapeModel::load(const std::filesystem::path& folder, ShapeModelInfo* info) {
  const std::string arch = model_architecture(folder);
  if (arch == "neuraltailor") {
    LoadedNeuralTailor l = load_neuraltailor(folder);
    if (info) *info = l.info;
    return ShapeModel(l.model);
  }
  if (arch == "lstm_baseline") {
    LoadedLstmBaseline l = load_lstm_baseline(folder);
    if (info) *info = l.info;
    return ShapeModel(l.model);
  }
  throw std::runtime_error(folder.string() + ": architecture '" + arch +
                           "' is not a shape model (expected neuraltailor or lstm_baseline)");
}

void ShapeModel::save(const std::filesystem::path& folder, const ShapeModelInfo& info) {
  if (neuraltailor_)
    save_model(folder, neuraltailor_, info);
  else
    save_model(folder, baseline_, info);
}

// The holders share their modules (ptr()), as LibTorch's module holders do.
ShapePrediction ShapeModel::forward(const torch::Tensor& points, const torch::Tensor& decoded) const {
  return neuraltailor_ ? neuraltailor_.ptr()->forward(points, decoded) : baseline_.ptr()->forward(points, decoded);
}

std::pair<torch::Tensor, torch::Tensor> ShapeModel::encode(const torch::Tensor& points) const {
  if (neuraltailor_) return neuraltailor_.ptr()->encode(points);
  return {baseline_.ptr()->encode(points), torch::Tensor()};
}

ShapePrediction ShapeModel::decode(const torch::Tensor& codes, const torch::Tensor& decoded) const {
  return neuraltailor_ ? neuraltailor_.ptr()->decode_codes(codes, decoded)
                       : baseline_.ptr()->decode_codes(codes, decoded);
}

torch::Tensor ShapeModel::presence(const torch::Tensor& codes) const {
  return neuraltailor_ ? neuraltailor_.ptr()->presence(codes) : baseline_.ptr()->presence(codes);
}

torch::Tensor ShapeModel::point_features(const torch::Tensor& points) const {
  return neuraltailor_ ? neuraltailor_.ptr()->point_features(points) : baseline_.ptr()->point_features(points);
}

int64_t ShapeModel::point_feature_size() const {
  return neuraltailor_ ? neuraltailor_->options().encoder.out_features() : baseline_->options().encoder.out_features();
}

torch::nn::Module& ShapeModel::module() {
  if (neuraltailor_) return *neuraltailor_;
  if (baseline_) return *baseline_;
  throw std::logic_error("ShapeModel: no model");
}

int64_t ShapeModel::edge_features() const {
  return neuraltailor_ ? neuraltailor_->options().decoder.edge_features : baseline_->options().decoder.edge_features;
}

int64_t ShapeModel::code_size() const {
  return neuraltailor_ ? neuraltailor_->options().decoder.code : baseline_->options().decoder.code;
}

}  // namespace nt::nn
