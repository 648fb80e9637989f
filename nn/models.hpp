// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The shape models: point cloud (standardized, [B, N, 3]) -> per panel class
// slot an edge sequence and a 3D placement, in standardized units.
//
//   nt::nn::NeuralTailor model(nt::nn::NeuralTailorOptions{});
//   model->eval();
//   c10::InferenceMode guard;
//   nt::nn::ShapePrediction out = model->forward(points);   // edges [B, 23, 14, 4]

#include "nn/edge_conv.hpp"
#include "nn/modules.hpp"
#include "nn/options.hpp"

#include <torch/torch.h>

namespace nt::nn {

struct ShapePrediction {
  torch::Tensor edges;      // [B, P, max_edges, edge_features]
  torch::Tensor rows;       // [B, P, max_edges] logits: the row is a real edge (not padding)
  torch::Tensor presence;   // [B, P] logits: the panel class is in the pattern
  torch::Tensor placement;  // [B, P, 7]: quaternion (x, y, z, w), universal translation
  torch::Tensor attention;  // [B, N, P] attention weights (NeuralTailor only; undefined for the baseline)
  torch::Tensor codes;      // [B, P, code] panel codes
};

// Two dynamic EdgeConv layers (3 -> features -> features), optionally with xyz appended.
class PointEncoderImpl : public torch::nn::Module {
 public:
  explicit PointEncoderImpl(const PointEncoderOptions& options);
  torch::Tensor forward(const torch::Tensor& points);  // [B, N, 3] -> [B, N, out_features()]
  const PointEncoderOptions& options() const { return options_; }
  EdgeConv& layer(int i) { return i == 0 ? first_ : second_; }

 private:
  PointEncoderOptions options_;
  EdgeConv first_{nullptr};
  EdgeConv second_{nullptr};
};
TORCH_MODULE(PointEncoder);

// Encoder + attention pooling (one code per panel class) + panel decoder.
class NeuralTailorImpl : public torch::nn::Module {
 public:
  explicit NeuralTailorImpl(const NeuralTailorOptions& options = {});
  // `decoded` (bool [B, P], optional): the slots whose edge sequences are
  // decoded (PanelDecoderImpl::forward); undefined = all.
  ShapePrediction forward(const torch::Tensor& points, const torch::Tensor& decoded = {});
  // The two halves of forward: points [B, N, 3] -> {panel codes [B, P, code],
  // attention [B, N, P]}, and codes -> edges and placement.
  std::pair<torch::Tensor, torch::Tensor> encode(const torch::Tensor& points);
  ShapePrediction decode_codes(const torch::Tensor& codes, const torch::Tensor& decoded = {});
  torch::Tensor presence(const torch::Tensor& codes);  // presence logits [B, P] alone
  // The encoder's per-point features [B, N, encoder.out_features()], before pooling.
  torch::Tensor point_features(const torch::Tensor& points) { return encoder_(points); }
  const NeuralTailorOptions& options() const { return options_; }

 private:
  NeuralTailorOptions options_;
  PointEncoder encoder_{nullptr};
  AttentionPooling attention_{nullptr};
  PanelDecoder decoder_{nullptr};
};
TORCH_MODULE(NeuralTailor);

// The paper's baseline: encoder without the xyz skip, mean pool, Linear to a
// garment code, a pattern LSTM unrolling P panel codes, the same panel decoder.
class LstmBaselineImpl : public torch::nn::Module {
 public:
  explicit LstmBaselineImpl(const LstmBaselineOptions& options = {});
  ShapePrediction forward(const torch::Tensor& points, const torch::Tensor& decoded = {});  // as NeuralTailor's
  torch::Tensor encode(const torch::Tensor& points);                                        // panel codes [B, P, code]
  ShapePrediction decode_codes(const torch::Tensor& codes, const torch::Tensor& decoded = {});
  torch::Tensor presence(const torch::Tensor& codes);
  torch::Tensor point_features(const torch::Tensor& points) { return encoder_(points); }  // as NeuralTailor's
  const LstmBaselineOptions& options() const { return options_; }

 private:
  LstmBaselineOptions options_;
  PointEncoder encoder_{nullptr};
  torch::nn::Linear to_garment_code_{nullptr};
  torch::nn::LSTM pattern_lstm_{nullptr};
  PanelDecoder decoder_{nullptr};
};
TORCH_MODULE(LstmBaseline);

// Which panel class each point lies on, from a shape model's per-point
// features (kept frozen): each point's features (and, with garment_context,
// their maximum over the cloud: what garment it is part of) -> two ReLU
// layers -> one logit per panel class (nn/point_placement.hpp). Without the
// garment's context, a point is read by its neighbourhood alone, which
// carries over to garment types the shape model was not trained on.
struct PointSegmenterOptions {
  int64_t features = 0;  // the shape model's encoder.out_features()
  int64_t hidden = 64;
  int64_t panel_classes = 0;
  bool garment_context = false;
};

class PointSegmenterImpl : public torch::nn::Module {
 public:
  explicit PointSegmenterImpl(const PointSegmenterOptions& options);
  torch::Tensor forward(const torch::Tensor& features);  // [B, N, features] -> logits [B, N, panel_classes]
  const PointSegmenterOptions& options() const { return options_; }

 private:
  PointSegmenterOptions options_;
  torch::nn::Linear first_{nullptr}, second_{nullptr}, out_{nullptr};
};
TORCH_MODULE(PointSegmenter);

}  // namespace nt::nn
