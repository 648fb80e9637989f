#pragma once
// Training a shape model (NeuralTailor or the LSTM baseline): Adam with the
// one-cycle schedule, batches balanced across garment types, validation every
// epoch, early stopping, checkpoints to resume from, a CSV log and loss plot.
//
// The output folder holds: model/ (the best model so far, by validation loss),
// checkpoint/ (the last epoch's model, optimizer and state), log.csv, loss.svg.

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
  int epochs = 350;
  int batch = 30;
  double max_lr = 0.002;
  double warmup = 0.3;
  int patience = 50;        // epochs without validation improvement before stopping
  double max_hours = 0;     // stop after this much training time (0: no limit); resumable
  std::uint64_t seed = 1;
  ShapeLossOptions loss{};
  bool progress = true;
  std::string recipe_json = "{}";  // recorded in the model's description (data, command, machine)
};

struct ShapeTrainingResult {
  int epochs_run = 0;     // in total, including those of earlier runs resumed from
  int best_epoch = -1;
  double best_validation = 0;
  double hours = 0;       // training time in total
  bool stopped_early = false;
  bool out_of_time = false;
};

ShapeTrainingResult train_shape_model(const ShapeTrainingOptions& options, const std::vector<TrainingSample>& train,
                                      const std::vector<TrainingSample>& validation, const PanelClasses& classes,
                                      const std::filesystem::path& output);

// Mean losses of a model over samples, in batches (no gradients).
ShapeLosses evaluate_losses(ShapeModel& model, const std::vector<TrainingSample>& samples, const Standardization& stats,
                            int batch, int epoch, const ShapeLossOptions& loss = {});

}  // namespace nt::nn
