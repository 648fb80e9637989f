// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The sizes of the networks, as plain structs whose defaults are the paper's
// (FACTS.md "NeuralTailor (attention model)", "Baseline", "Stitch model").
// Torch-free, so that a model file's description can be read without LibTorch.

#include <cstdint>
#include <vector>

namespace nt::nn {

// A dynamic EdgeConv layer: message h([x_i, x_j - x_i]) over the k nearest
// neighbours in the layer's input feature space (the point itself included),
// max over neighbours. h maps 2 * in -> hidden... -> out.
struct EdgeConvOptions {
  int64_t in = 3;
  std::vector<int64_t> hidden{200, 200};
  int64_t out = 150;
  int64_t k = 5;
  // true: the first Linear of h runs on the N points and is gathered afterwards
  // (same result as gathering the N * k edge features first, less work).
  bool efficient = true;
};

// Two EdgeConv layers, 3 -> features -> features, optionally with the input
// xyz appended to each point's features (features + 3).
struct PointEncoderOptions {
  std::vector<int64_t> hidden{200, 200};
  int64_t features = 150;
  int64_t k = 5;
  bool xyz_skip = true;
  bool efficient = true;
  int64_t out_features() const { return features + (xyz_skip ? 3 : 0); }
};

// Edge sequence of one panel from its code: an LSTM fed the code at every step,
// then Linear hidden -> edge_features per step; placement Linear code -> 7.
struct PanelDecoderOptions {
  int64_t code = 250;
  int64_t hidden = 250;
  int64_t layers = 3;
  int64_t max_edges = 14;
  int64_t edge_features = 4;  // 8 with stitch tags: 4 + 3-d tag + free/stitched logit
  int64_t placement = 7;      // quaternion (x, y, z, w) + universal translation
};

struct NeuralTailorOptions {
  PointEncoderOptions encoder{};
  std::vector<int64_t> attention_hidden{153, 153};  // per-point MLP 153 -> 153 -> 153 -> P
  int64_t panel_classes = 23;
  PanelDecoderOptions decoder{};
};

struct LstmBaselineOptions {
  PointEncoderOptions encoder{{200, 200}, 150, 5, /*xyz_skip=*/false, true};
  int64_t panel_classes = 23;
  int64_t pattern_lstm_layers = 2;  // unrolls the garment code into P panel codes
  PanelDecoderOptions decoder{};    // decoder.code is also the garment code size
  // Edge output 8 instead of 4; the model sets decoder.edge_features from this.
  bool stitch_tags = false;
};

// The stitch model's input counts (nn/stitch_model.hpp, raw_pair_inputs).
constexpr int kEdgeInputs = 16, kGeometryInputs = 20;

struct StitchMlpOptions {
  int64_t in = 16;  // two edges: 3D start, 3D end, (cx, cy) each; 20: and their lengths and distance (stitch_model.hpp)
  std::vector<int64_t> hidden{200, 200, 200};
};

}  // namespace nt::nn
