// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Patterns predicted by a shape model from point clouds, in batches.

#include "nn/pattern_tensor.hpp"
#include "nn/shape_model.hpp"

#include <vector>

namespace nt::nn {

// Garment `b` of a batch prediction, as pattern_from_prediction reads it.
GarmentOutput garment_output(const ShapePrediction& prediction, int64_t b);

// Panel codes [B, P, code] -> the network output, with only the slots that
// pattern_from_prediction will read as present (present_slots) decoded: the
// same patterns as decoding all, for the cost of the panels there are.
ShapePrediction decode_present(const ShapeModel& model, const torch::Tensor& codes, const PresenceGroups& groups,
                               const PredictionReading& reading = {});

struct Prediction {
  PredictedPattern pattern;
  torch::Tensor attention;  // [N, P] (NeuralTailor), undefined for the baseline
};

// clouds: [N, 3] in cm each, in the model's frame (centred on the input's
// centroid, as pcl.align and the training data make them), not standardized.
std::vector<Prediction> predict_patterns(ShapeModel& model, const ShapeModelInfo& info,
                                         const std::vector<torch::Tensor>& clouds, int batch = 16,
                                         const PredictionReading& reading = {});

}  // namespace nt::nn
