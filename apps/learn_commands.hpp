// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>
#include <vector>

namespace nt {

// `neuraltailor train CONFIG --output MODEL_DIR`: the shape model, then the stitch
// model. With nproc > 1 (and no RANK in the environment) the command starts
// nproc - 1 more processes of itself (`argv` without --nproc) for data-parallel
// training; with MASTER_ADDR, MASTER_PORT, RANK and WORLD_SIZE set it joins
// that group instead.
int train_command(const std::string& config, const std::string& output, const std::vector<std::string>& overrides,
                  int nproc = 1, const std::vector<std::string>& argv = {});

struct EvalArgs {
  std::string model_dir, dataset, output;
  std::string config = "configs/neuraltailor.yaml";  // the pipeline measured, as `run` runs it
  std::string input_kind = "sim";                    // sim or scan_imitation
  int threads = 1, batch = 1;
  double noise_sigma_cm = 0;
  bool validation = false;             // measure the validation split instead of test and unseen
  bool drape = false;                  // also drape every prediction (configs/drape_patterns.yaml beside the config)
  std::vector<std::string> overrides;  // --set, applied to the pipeline
};

// `neuraltailor eval MODEL_DIR --input DATASET [--output DIR]`: the paper's tables,
// computed from what the pipeline of the config writes for each test sample.
int eval_command(const EvalArgs& args);

// The networks' threads for `run` and `eval` alike: one torch thread per runner
// thread (inputs in parallel with --threads), so that both compute the same
// numbers in the same order.
void configure_inference_threads();

// `neuraltailor compare PREDICTED TRUTH`: the metrics of one predicted
// specification.json against the true one, as JSON.
int compare_command(const std::string& predicted, const std::string& truth);

// Records in MODEL_DIR/stitch/model.json the kinds of seam (panel class, edge,
// edge count on both sides) of the seen-type garments of `dataset` (every
// split but "unseen"); nn.classify_stitches then sews two panel shapes those
// garments sew together only as they do.
// `train` records them from its own training garments.
int seams_command(const std::string& model_dir, const std::string& dataset);
// Trains MODEL_DIR's point segmenter on DATASET and writes it to
// MODEL_DIR/segmentation (nn/point_placement.hpp).
// parts, outfits: how many of each (nn/training_data.hpp) the segmenter also
// learns from, as shares of the training garments.
int segment_command(const std::string& model_dir, const std::string& dataset, int threads, double parts = 0.3,
                    double outfits = 0.15);

// `neuraltailor sweep CONFIG --input DATASET --output DIR`: the tables at each
// noise level of the config's `sweep:` block, as CSV, Markdown and a plot.
int sweep_command(const std::string& config, const std::string& dataset, const std::string& output, int threads);

}  // namespace nt
