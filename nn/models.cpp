// SPDX-License-Identifier: BSD-3-Clause
#include "nn/models.hpp"

#include <stdexcept>

namespace nt::nn {
namespace {

EdgeConvOptions edge_conv_options(const PointEncoderOptions& o, int64_t in) {
  EdgeConvOptions e;
  e.in = in;
  e.hidden = o.hidden;
  e.out = o.features;
  e.k = o.k;
  e.efficient = o.efficient;
  return e;
}

ShapePrediction decode(PanelDecoder& decoder, const torch::Tensor& codes, const torch::Tensor& decoded) {
  const int64_t b = codes.size(0), p = codes.size(1);
  const PanelOutput d =
      decoder->forward(codes.reshape({b * p, -1}), decoded.defined() ? decoded.reshape({b * p}) : decoded);
  ShapePrediction out;
  out.edges = d.edges.reshape({b, p, d.edges.size(1), d.edges.size(2)});
  out.rows = d.rows.reshape({b, p, d.rows.size(1)});
  out.presence = d.presence.reshape({b, p});
  out.placement = d.placement.reshape({b, p, -1});
  out.codes = codes;
  return out;
}

}  // namespace

PointEncoderImpl::PointEncoderImpl(const PointEncoderOptions& options) : options_(options) {
  first_ = register_module("edge_conv1", EdgeConv(edge_conv_options(options, 3)));
  second_ = register_module("edge_conv2", EdgeConv(edge_conv_options(options, options.features)));
}

torch::Tensor PointEncoderImpl::forward(const torch::Tensor& points) {
  const torch::Tensor features = second_(first_(points));
  return options_.xyz_skip ? torch::cat({features, points}, -1) : features;
}

NeuralTailorImpl::NeuralTailorImpl(const NeuralTailorOptions& options) : options_(options) {
  encoder_ = register_module("encoder", PointEncoder(options.encoder));
  attention_ = register_module("attention", AttentionPooling(options.encoder.out_features(), options.panel_classes,
                                                             options.attention_hidden, options.decoder.code));
  decoder_ = register_module("decoder", PanelDecoder(options.decoder));
}

std::pair<torch::Tensor, torch::Tensor> NeuralTailorImpl::encode(const torch::Tensor& points) {
  return attention_(encoder_(points));
}

ShapePrediction NeuralTailorImpl::decode_codes(const torch::Tensor& codes, const torch::Tensor& decoded) {
  return decode(decoder_, codes, decoded);
}

torch::Tensor NeuralTailorImpl::presence(const torch::Tensor& codes) { return decoder_->presence(codes); }

ShapePrediction NeuralTailorImpl::forward(const torch::Tensor& points, const torch::Tensor& decoded) {
  auto [codes, weights] = encode(points);
  ShapePrediction out = decode_codes(codes, decoded);
  out.attention = weights;
  return out;
}

LstmBaselineImpl::LstmBaselineImpl(const LstmBaselineOptions& options) : options_(options) {
  options_.decoder.edge_features = options.stitch_tags ? 8 : 4;
  encoder_ = register_module("encoder", PointEncoder(options.encoder));
  to_garment_code_ =
      register_module("to_garment_code", torch::nn::Linear(options.encoder.out_features(), options.decoder.code));
  pattern_lstm_ =
      register_module("pattern_lstm", torch::nn::LSTM(torch::nn::LSTMOptions(options.decoder.code, options.decoder.code)
                                                          .num_layers(options.pattern_lstm_layers)
                                                          .batch_first(true)));
  decoder_ = register_module("decoder", PanelDecoder(options_.decoder));
}

torch::Tensor LstmBaselineImpl::encode(const torch::Tensor& points) {
  const torch::Tensor garment = to_garment_code_(encoder_(points).mean(1));  // [B, code]
  const int64_t b = garment.size(0), p = options_.panel_classes;
  const torch::Tensor input = garment.unsqueeze(1).expand({b, p, garment.size(1)}).contiguous();
  return std::get<0>(pattern_lstm_->forward(input));  // zero initial state
}

ShapePrediction LstmBaselineImpl::decode_codes(const torch::Tensor& codes, const torch::Tensor& decoded) {
  return decode(decoder_, codes, decoded);
}

torch::Tensor LstmBaselineImpl::presence(const torch::Tensor& codes) { return decoder_->presence(codes); }

ShapePrediction LstmBaselineImpl::forward(const torch::Tensor& points, const torch::Tensor& decoded) {
  return decode_codes(encode(points), decoded);
}

PointSegmenterImpl::PointSegmenterImpl(const PointSegmenterOptions& options) : options_(options) {
  if (options.features < 1 || options.hidden < 1 || options.panel_classes < 1)
    throw std::invalid_argument("PointSegmenter: features, hidden and panel_classes must be positive");
  const int64_t in = options.garment_context ? 2 * options.features : options.features;
  first_ = register_module("first", torch::nn::Linear(in, options.hidden));
  second_ = register_module("second", torch::nn::Linear(options.hidden, options.hidden));
  out_ = register_module("out", torch::nn::Linear(options.hidden, options.panel_classes));
}

torch::Tensor PointSegmenterImpl::forward(const torch::Tensor& features) {
  torch::Tensor in = features;
  if (options_.garment_context)
    in = torch::cat({features, std::get<0>(features.max(1, /*keepdim=*/true)).expand_as(features)}, -1);
  const torch::Tensor x = torch::relu(first_(in));
  return out_(torch::relu(second_(x)));
}

}  // namespace nt::nn
