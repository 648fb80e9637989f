#pragma once
// The paper's tables for a trained model: patterns predicted for the test
// samples of the seen types and for the unseen types, measured with the
// metrics of garment/metrics.hpp, overall and per garment type.

#include "garment/metrics.hpp"
#include "garment/symmetry.hpp"
#include "nn/pattern_tensor.hpp"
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

struct EvaluationOptions {
  double noise_sigma_cm = 0;  // Gaussian noise added to every point coordinate before prediction
  std::uint64_t seed = 0;     // of the noise
  // post.symmetry on the predictions, after the stitch model (as
  // configs/neuraltailor.yaml does); `symmetry_before_stitches` mirrors the
  // shapes before the stitch model runs instead (stitch lengths still after).
  bool symmetry = false;
  bool symmetry_before_stitches = false;
  SymmetryOptions symmetry_options;
  PredictionReading reading;  // how predicted rows are read as panels
};

// `stitch` may be null (no stitch model: the stitch columns stay empty).
EvaluationSet evaluate_set(const std::string& name, ShapeModel& shape, const ShapeModelInfo& info, StitchMlp* stitch,
                           const StitchModelInfo* stitch_info, const std::vector<TrainingSample>& samples,
                           const EvaluationOptions& options = {});

// The number of points the model was trained with (its recipe), or `fallback`.
int training_points(const ShapeModelInfo& info, int fallback = 2000);

// Table 1 (shape) and Table 2 (stitches) of the paper, per set and per type, as Markdown.
std::string evaluation_markdown(const Evaluation& evaluation);
std::string evaluation_json(const Evaluation& evaluation);

}  // namespace nt::nn
