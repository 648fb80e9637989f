// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper's tables for a trained model, as `neuraltailor eval` fills them from
// the patterns its pipeline writes for the test samples of the seen types and for
// the unseen types (garment/metrics.hpp), overall and per garment type.

#include "garment/metrics.hpp"
#include "nn/model_file.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace nt::nn {

struct EvaluationSet {
  std::string name;  // "seen" or "unseen"
  MetricsSummary overall;
  std::map<std::string, MetricsSummary> per_type;
};

struct Evaluation {
  std::string model;  // the model folder
  std::vector<EvaluationSet> sets;
  bool stitches = false;  // a stitch model was measured too
};

// The number of points the model was trained with (its recipe), or `fallback`.
int training_points(const ShapeModelInfo& info, int fallback = 2000);

// Table 1 (shape) and Table 2 (stitches) of the paper, per set and per type, as Markdown.
std::string evaluation_markdown(const Evaluation& evaluation);
std::string evaluation_json(const Evaluation& evaluation);

}  // namespace nt::nn
