#pragma once
// The paper's tables for a trained model: patterns predicted for the test
// samples of the seen types and for the unseen types, measured with the
// metrics of garment/metrics.hpp, overall and per garment type.

#include "garment/metrics.hpp"
#include "nn/shape_model.hpp"
#include "nn/stitch_model.hpp"
#include "nn/training_data.hpp"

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

// `stitch` may be null (no stitch model: the stitch columns stay empty).
EvaluationSet evaluate_set(const std::string& name, ShapeModel& shape, const ShapeModelInfo& info, StitchMlp* stitch,
                           const StitchModelInfo* stitch_info, const std::vector<TrainingSample>& samples);

// Table 1 (shape) and Table 2 (stitches) of the paper, per set and per type, as Markdown.
std::string evaluation_markdown(const Evaluation& evaluation);
std::string evaluation_json(const Evaluation& evaluation);

}  // namespace nt::nn
