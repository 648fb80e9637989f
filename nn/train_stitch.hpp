// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The second training step: the stitch MLP, trained on the edges of patterns
// that the trained shape model predicts for the training set (read exactly as
// inference reads them, from clean and from noisy clouds), with stitch labels
// carried over from the ground truth by panel class and edge index. Each
// pattern's batch holds its stitched pairs and as many non-stitched ones, half
// of those the hardest: edges lying close to each other in 3D. The probability
// threshold is then tuned on the validation patterns.

#include "nn/stitch_model.hpp"
#include "nn/training_data.hpp"

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace nt::nn {

struct StitchExample {
  std::string type;
  Pattern predicted;
  std::set<std::pair<std::pair<std::string, int>, std::pair<std::string, int>>> stitched;  // ordered (a < b)
  bool classes_right = false;  // the prediction has the truth's panel classes, no more, no fewer
};

// Labels of a predicted pattern from the truth: a true stitch between class A
// edge i and class B edge j is a stitch of the predicted panels of classes A and
// B, edges i and j, where the prediction has them.
StitchExample label_prediction(const Pattern& truth, const Pattern& predicted, const std::string& type);

struct StitchTrainingOptions {
  int epochs = 60;
  int patterns_per_batch = 30;
  int pairs_per_pattern = 200;  // stitched (oversampled) and as many not stitched
  double hard_negatives = 0.5;  // share of the non-stitched pairs drawn from the nearest edge pairs
  double max_lr = 0.002;
  int patience = 15;
  std::uint64_t seed = 1;
  bool progress = true;
  std::string recipe_json = "{}";
  int inputs = kEdgeInputs;  // or kGeometryInputs: the edges' lengths and distance too (stitch_model.hpp)
};

struct StitchScores {
  double precision = 0, recall = 0;  // means over patterns
  int patterns = 0;
};
StitchScores score_stitches(StitchMlp& model, const StitchModelInfo& info, const std::vector<StitchExample>& examples,
                            double threshold);
// The threshold of best F1 (of the mean precision and recall) on `examples`, of 0.05, 0.10, ... 0.95.
double tune_stitch_threshold(StitchMlp& model, const StitchModelInfo& info, const std::vector<StitchExample>& examples);

struct StitchTrainingResult {
  int epochs_run = 0, best_epoch = -1;
  StitchScores best{};  // on validation, at the tuned threshold
  double threshold = 0.5;
  double hours = 0;
};

// Writes <output>/model (best by validation F1), log.csv and loss.svg.
StitchTrainingResult train_stitch_model(const StitchTrainingOptions& options, const std::vector<StitchExample>& train,
                                        const std::vector<StitchExample>& validation,
                                        const std::filesystem::path& output);

}  // namespace nt::nn
