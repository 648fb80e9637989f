#pragma once
#include <string>
#include <vector>

namespace nt {

// `neuraltailor train CONFIG --output MODEL_DIR`: the shape model, then the stitch model.
int train_command(const std::string& config, const std::string& output, const std::vector<std::string>& overrides);

struct EvalArgs {
  std::string model_dir, dataset, output;
  std::string input_kind = "sim";  // sim or scan_imitation
  int threads = 1;
  bool symmetry = false;
  double noise_sigma_cm = 0;
  double padding_tolerance = 0.1;  // see nn::PredictionReading
  bool validation = false;         // measure the validation split instead of test and unseen
};

// `neuraltailor eval MODEL_DIR --input DATASET [--output DIR]`: the paper's tables.
int eval_command(const EvalArgs& args);

// `neuraltailor sweep CONFIG --input DATASET --output DIR`: the tables at each
// noise level of the config's `sweep:` block, as CSV, Markdown and a plot.
int sweep_command(const std::string& config, const std::string& dataset, const std::string& output, int threads);

}  // namespace nt
