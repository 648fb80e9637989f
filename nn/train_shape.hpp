// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Training a shape model (NeuralTailor or the LSTM baseline): Adam with the
// one-cycle schedule, batches balanced across garment types, validation every
// epoch, early stopping, checkpoints to resume from, a CSV log and loss plot.
//
// The output folder holds: model/ (the best model so far, by validation loss),
// checkpoint/ (the last epoch's model, optimizer and state), log.csv, loss.svg.
// With several processes (ShapeTrainingOptions::parallel) each takes every
// world-th garment of each batch and the gradients are summed before the step:
// the same steps as one process on the whole batch.

#include "nn/distributed.hpp"
#include "nn/losses.hpp"
#include "nn/options.hpp"
#include "nn/shape_model.hpp"
#include "nn/training_data.hpp"

#include <filesystem>
#include <string>

namespace nt::nn {

struct ShapeTrainingOptions {
  std::string architecture = "neuraltailor";  // or "lstm_baseline"
  NeuralTailorOptions neuraltailor{};
  LstmBaselineOptions baseline{};
  int points = 2000;       // drawn afresh each epoch from every garment's dense cloud
  double jitter_cm = 0.1;  // Gaussian jitter of the training points
  int epochs = 350;
  int batch = 30;
  double max_lr = 0.002;
  double warmup = 0.3;
  int patience = 50;     // epochs without validation improvement before stopping
  double max_hours = 0;  // stop after this much training time (0: no limit); resumable
  std::uint64_t seed = 1;
  // Start from this shape model folder (its weights, standardization and
  // presence groups: fine-tuning) instead of new weights; empty: from scratch.
  // Its architecture must be `architecture`; its layer sizes are kept.
  std::filesystem::path init;
  ShapeLossOptions loss{};
  bool progress = true;
  std::string recipe_json = "{}";  // recorded in the model's description (data, command, machine)
  // Data-parallel: this process's group (null: one process). Every process
  // takes its share of each batch; only rank 0 writes the output folder.
  DataParallel* parallel = nullptr;
};

// The shape model of a training recipe: `architecture` is "neuraltailor",
// "lstm_baseline" or "lstm_baseline_tags" (the baseline with stitch tags on
// its edges); `sizes` "paper" (the paper's layers), "small" or "tiny" (for
// quick runs and tests). Throws std::invalid_argument for other names.
void choose_architecture(ShapeTrainingOptions& options, const std::string& architecture, const std::string& sizes);

struct ShapeTrainingResult {
  int epochs_run = 0;  // in total, including those of earlier runs resumed from
  int best_epoch = -1;
  double best_validation = 0;
  double hours = 0;  // training time in total
  bool stopped_early = false;
  bool out_of_time = false;
};

ShapeTrainingResult train_shape_model(const ShapeTrainingOptions& options, const std::vector<TrainingSample>& train,
                                      const std::vector<TrainingSample>& validation, const PanelClasses& classes,
                                      const std::filesystem::path& output);

// Mean losses of a model over samples, in batches (no gradients), on the first
// `points` of each cloud; with `parallel`, each process measures its share and
// every process gets the mean over all samples.
ShapeLosses evaluate_losses(ShapeModel& model, const std::vector<TrainingSample>& samples, const Standardization& stats,
                            int batch, int epoch, int points, const LossScale& scale, const ShapeLossOptions& loss = {},
                            DataParallel* parallel = nullptr);

// One optimizer step's gradients (accumulated into the parameters' .grad, which
// should be zero) for the garments `batch` of `samples`, whose loss is returned:
// with `parallel`, this process's share, summed over the processes so that the
// gradient is that of the whole batch's mean loss.
ShapeLosses batch_gradients(ShapeModel& model, const std::vector<TrainingSample>& samples,
                            const std::vector<int>& batch, const Standardization& stats, const LossScale& scale,
                            const PointDraw& draw, int epoch, const ShapeLossOptions& loss = {},
                            DataParallel* parallel = nullptr);

}  // namespace nt::nn
