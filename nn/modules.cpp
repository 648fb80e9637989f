// SPDX-License-Identifier: BSD-3-Clause
#include "nn/modules.hpp"

#include "nn/sparsemax.hpp"
#include "nn/threads.hpp"

#include <stdexcept>
#include <string>

namespace nt::nn {

MlpImpl::MlpImpl(std::vector<int64_t> sizes) : sizes_(std::move(sizes)) {
  if (sizes_.size() < 2) throw std::invalid_argument("Mlp: needs at least an input and an output size");
  for (std::size_t i = 0; i + 1 < sizes_.size(); ++i)
    layers_.push_back(register_module("linear" + std::to_string(i), torch::nn::Linear(sizes_[i], sizes_[i + 1])));
  // He initialisation keeps the activations' variance through the ReLUs. With
  // LibTorch's default (uniform, bound 1/sqrt(fan_in)) each layer shrinks the
  // signal's variance about six times; without normalisation layers the input
  // reached the panel decoder a thousand times weaker than the biases, and
  // training learned little more than the mean pattern of each panel class.
  torch::NoGradGuard no_grad;
  for (auto& layer : layers_) {
    torch::nn::init::kaiming_normal_(layer->weight, 0.0, torch::kFanIn, torch::kReLU);
    layer->bias.zero_();
  }
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) { return forward_after_first(layers_.front()(x)); }

torch::Tensor MlpImpl::forward_after_first(torch::Tensor first_pre_activation) {
  // In place: the pre-activations are temporaries, and an inference spends as much
  // time writing fresh ReLU outputs as in the matrix products.
  torch::Tensor h = std::move(first_pre_activation);
  for (std::size_t i = 1; i < layers_.size(); ++i) h = layers_[i](h.relu_());
  return h;
}

torch::Tensor map_row_blocks(const torch::Tensor& x, const std::function<torch::Tensor(const torch::Tensor&)>& fn) {
  const int64_t rows = x.size(0);
  const int64_t blocks = std::min(item_parallelism(), rows);
  if (blocks <= 1) return fn(x);
  std::vector<torch::Tensor> results(static_cast<std::size_t>(blocks));
  const int64_t step = (rows + blocks - 1) / blocks;
  for_each_item(blocks, [&](int64_t b) {
    const int64_t begin = b * step;
    const int64_t length = std::min(rows, begin + step) - begin;
    if (length > 0) results[static_cast<std::size_t>(b)] = fn(x.narrow(0, begin, length));
  });
  std::vector<torch::Tensor> filled;
  for (auto& r : results)
    if (r.defined()) filled.push_back(r);
  return torch::cat(filled, 0);
}

AttentionPoolingImpl::AttentionPoolingImpl(int64_t features, int64_t panel_classes, std::vector<int64_t> hidden,
                                           int64_t code) {
  std::vector<int64_t> sizes{features};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(panel_classes);
  scores_ = register_module("scores", Mlp(sizes));
  to_code_ = register_module("to_code", torch::nn::Linear(features, code));
}

std::pair<torch::Tensor, torch::Tensor> AttentionPoolingImpl::forward(const torch::Tensor& features) {
  const int64_t b = features.size(0), n = features.size(1), f = features.size(2);
  const torch::Tensor flat = features.reshape({b * n, f});
  const torch::Tensor scores = map_row_blocks(flat, [&](const torch::Tensor& rows) { return scores_(rows); });
  const torch::Tensor weights = sparsemax(scores).reshape({b, n, -1});
  // mean_n w[b, n, p] * f[b, n, :]
  const torch::Tensor pooled = torch::bmm(weights.transpose(1, 2), features) / static_cast<double>(n);
  return {to_code_(pooled), weights};
}

PanelDecoderImpl::PanelDecoderImpl(const PanelDecoderOptions& options) : options_(options) {
  lstm_ = register_module(
      "lstm", torch::nn::LSTM(
                  torch::nn::LSTMOptions(options.code, options.hidden).num_layers(options.layers).batch_first(true)));
  to_edge_ = register_module("to_edge", torch::nn::Linear(options.hidden, options.edge_features + 1));
  to_placement_ = register_module("to_placement", torch::nn::Linear(options.code, options.placement));
  to_presence_ = register_module("to_presence", torch::nn::Linear(options.code, 1));
}

PanelOutput PanelDecoderImpl::forward(const torch::Tensor& codes, const torch::Tensor& decoded) {
  const int64_t steps = options_.max_edges, f = options_.edge_features;
  auto sequences = [&](const torch::Tensor& chosen) {
    return map_row_blocks(chosen, [&](const torch::Tensor& rows) {
      const torch::Tensor input = rows.unsqueeze(1).expand({rows.size(0), steps, rows.size(1)}).contiguous();
      // No initial state given: LibTorch starts from zeros, the same for every forward.
      const torch::Tensor hidden = std::get<0>(lstm_->forward(input));
      return to_edge_(hidden);
    });
  };
  torch::Tensor per_step;  // [M, steps, f + 1]
  if (!decoded.defined()) {
    per_step = sequences(codes);
  } else {
    const torch::Tensor index = decoded.to(torch::kBool).reshape({-1}).nonzero().squeeze(1);
    torch::Tensor undecoded = torch::zeros({codes.size(0), steps, f + 1}, codes.options());
    undecoded.select(-1, f).fill_(kUndecodedRowLogit);
    per_step = index.numel() == 0 ? undecoded : undecoded.index_copy(0, index, sequences(codes.index_select(0, index)));
  }
  return {per_step.narrow(-1, 0, f), per_step.select(-1, f), presence(codes), to_placement_(codes)};
}

torch::Tensor PanelDecoderImpl::presence(const torch::Tensor& codes) { return to_presence_(codes).squeeze(-1); }

StitchMlpImpl::StitchMlpImpl(const StitchMlpOptions& options) : options_(options) {
  std::vector<int64_t> sizes{options.in};
  sizes.insert(sizes.end(), options.hidden.begin(), options.hidden.end());
  sizes.push_back(1);
  mlp_ = register_module("mlp", Mlp(sizes));
}

torch::Tensor StitchMlpImpl::forward(const torch::Tensor& pairs) { return mlp_(pairs).squeeze(-1); }

}  // namespace nt::nn
