// SPDX-License-Identifier: BSD-3-Clause
#include "nn/train_shape.hpp"

#include "garment/atomic_file.hpp"
#include "nn/loss_log.hpp"
#include "nn/one_cycle.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

namespace fs = std::filesystem;

namespace nt::nn {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string clock_text(double seconds) {
  const long s = std::lround(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

struct State {  // what a checkpoint remembers besides the weights
  int next_epoch = 0, best_epoch = -1, stale = 0;
  double best_validation = 1e300, train_seconds = 0;
  long step = 0;
};

void save_state(const fs::path& file, const State& s) {
  nlohmann::json j = {{"next_epoch", s.next_epoch},           {"best_epoch", s.best_epoch},       {"stale", s.stale},
                      {"best_validation", s.best_validation}, {"train_seconds", s.train_seconds}, {"step", s.step}};
  write_file_atomic(file, j.dump(2) + "\n");
}

State load_state(const fs::path& file) {
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  State s;
  s.next_epoch = j.at("next_epoch");
  s.best_epoch = j.at("best_epoch");
  s.stale = j.at("stale");
  s.best_validation = j.at("best_validation");
  s.train_seconds = j.at("train_seconds");
  s.step = j.at("step");
  return s;
}

double value(const torch::Tensor& t) { return t.defined() ? t.item<double>() : 0.0; }

// Presence, rows and (for the baseline with tags) the tag terms.
double extra(const ShapeLosses& l) {
  return value(l.presence) + value(l.rows) + value(l.tags.similarity) + value(l.tags.separation) +
         value(l.tags.free_class);
}

}  // namespace

ShapeLosses evaluate_losses(ShapeModel& model, const std::vector<TrainingSample>& samples, const Standardization& stats,
                            int batch, int epoch, int points, const LossScale& scale, const ShapeLossOptions& loss,
                            DataParallel* parallel) {
  torch::NoGradGuard no_grad;
  model.module().eval();
  std::vector<int> all;
  for (size_t i = 0; i < samples.size(); ++i) all.push_back(int(i));
  const std::vector<int> mine = parallel ? shard_of_batch(all, parallel->rank(), parallel->world()) : all;
  // Weighted sums: total, edge, loop, placement, the rest; and the count.
  torch::Tensor sums = torch::zeros({6}, torch::kFloat64);
  auto acc = sums.accessor<double, 1>();
  for (size_t i = 0; i < mine.size(); i += size_t(batch)) {
    const std::vector<int> idx(mine.begin() + long(i), mine.begin() + long(std::min(mine.size(), i + size_t(batch))));
    const ShapeTargets targets = make_targets(batch_tensors(samples, idx), stats, torch::kFloat32, scale);
    const ShapeLosses l = shape_losses(
        model.forward(batch_points(samples, idx, stats, PointDraw{points, 0, nullptr}), targets.present),
        targets, epoch, loss);
    const double w = double(idx.size());
    acc[0] += w * value(l.total), acc[1] += w * value(l.edge), acc[2] += w * value(l.loop);
    acc[3] += w * value(l.placement), acc[4] += w * extra(l), acc[5] += w;
  }
  if (parallel) parallel->sum(sums);
  const double n = std::max(1.0, sums[5].item<double>());
  ShapeLosses mean;
  mean.total = torch::tensor(sums[0].item<double>() / n), mean.edge = torch::tensor(sums[1].item<double>() / n);
  mean.loop = torch::tensor(sums[2].item<double>() / n), mean.placement = torch::tensor(sums[3].item<double>() / n);
  mean.tags.similarity = torch::tensor(sums[4].item<double>() / n);
  return mean;
}

ShapeLosses batch_gradients(ShapeModel& model, const std::vector<TrainingSample>& samples,
                            const std::vector<int>& batch, const Standardization& stats, const LossScale& scale,
                            const PointDraw& draw, int epoch, const ShapeLossOptions& loss, DataParallel* parallel) {
  const std::vector<int> mine = parallel ? shard_of_batch(batch, parallel->rank(), parallel->world()) : batch;
  ShapeLosses l;
  if (!mine.empty()) {
    const ShapeTargets targets = make_targets(batch_tensors(samples, mine), stats, torch::kFloat32, scale);
    // Absent panels have no edge loss: only the present ones are decoded.
    l = shape_losses(model.forward(batch_points(samples, mine, stats, draw), targets.present), targets, epoch, loss);
    l.total.backward();
  }
  if (!parallel) return l;
  // Each process's gradient is of its share's mean loss: weigh it by the share,
  // sum over the processes, divide by the batch. One flat buffer, one reduction.
  std::vector<torch::Tensor> grads;
  for (auto& p : model.module().parameters())
    grads.push_back(p.grad().defined() ? p.grad().reshape({-1}) : torch::zeros({p.numel()}, p.options()));
  torch::Tensor flat = torch::cat(grads) * double(mine.size());
  parallel->sum(flat);
  flat /= double(batch.size());
  int64_t offset = 0;
  for (auto& p : model.module().parameters()) {
    const torch::Tensor g = flat.narrow(0, offset, p.numel()).view(p.sizes());
    if (p.grad().defined())
      p.mutable_grad().copy_(g);
    else
      p.mutable_grad() = g.clone();
    offset += p.numel();
  }
  return l;
}

namespace {

template <class Options>
void scale_sizes(Options& o, const std::string& sizes) {
  if (sizes == "paper") return;
  const int64_t w = sizes == "small" ? 64 : 16;
  o.encoder.hidden = {w, w};
  o.encoder.features = w;
  o.decoder.code = w;
  o.decoder.hidden = w;
  o.decoder.layers = sizes == "small" ? 2 : 1;
}

}  // namespace

void choose_architecture(ShapeTrainingOptions& so, const std::string& architecture, const std::string& sizes) {
  if (architecture != "neuraltailor" && architecture != "lstm_baseline" && architecture != "lstm_baseline_tags")
    throw std::invalid_argument("unknown architecture \"" + architecture +
                                "\" (neuraltailor, lstm_baseline, lstm_baseline_tags)");
  if (sizes != "paper" && sizes != "small" && sizes != "tiny")
    throw std::invalid_argument("unknown sizes \"" + sizes + "\" (paper, small, tiny)");
  so.architecture = architecture == "lstm_baseline_tags" ? "lstm_baseline" : architecture;
  so.baseline.stitch_tags = architecture == "lstm_baseline_tags";
  if (so.baseline.stitch_tags) so.baseline.decoder.edge_features = 8;
  scale_sizes(so.neuraltailor, sizes);
  scale_sizes(so.baseline, sizes);
  if (sizes != "paper") {
    const int64_t f = so.neuraltailor.encoder.out_features();
    so.neuraltailor.attention_hidden = {f, f};
  }
}

ShapeTrainingResult train_shape_model(const ShapeTrainingOptions& o, const std::vector<TrainingSample>& train,
                                      const std::vector<TrainingSample>& validation, const PanelClasses& classes,
                                      const fs::path& output) {
  if (train.empty()) throw std::invalid_argument("no training samples");
  DataParallel* const parallel = o.parallel;
  const bool writer = !parallel || parallel->rank() == 0;  // only rank 0 writes
  if (writer) fs::create_directories(output);
  const fs::path checkpoint = output / "checkpoint";
  torch::manual_seed(o.seed);

  ShapeModelInfo info;
  info.classes = classes;
  ShapeModel model;
  State state;
  const bool resume = fs::exists(checkpoint / "state.json");
  // A run starts from its own checkpoint, else from `init`, else from new weights.
  const fs::path start = resume ? checkpoint / "model" : o.init;
  if (!start.empty()) {
    model = ShapeModel::load(start, &info);
    if (model.architecture() != o.architecture)
      throw std::runtime_error(start.string() + ": holds a " + model.architecture() + " model, not " +
                               o.architecture);
    if (!resume && !(info.classes == classes))
      throw std::runtime_error(start.string() + ": its panel classes are not those of the training data");
  }
  if (resume) state = load_state(checkpoint / "state.json");
  std::vector<PatternTensors> train_tensors;
  for (const auto& s : train) train_tensors.push_back(s.tensors);
  const LossScale scale = LossScale::of(train_tensors);
  if (start.empty()) {
    std::vector<torch::Tensor> clouds;
    for (const auto& s : train) clouds.push_back(s.points);
    info.stats = fit_standardization(train_tensors, clouds);  // from the training set only
    info.presence_groups = fit_presence_groups(train_tensors);
    if (o.architecture == "neuraltailor") {
      NeuralTailorOptions nto = o.neuraltailor;
      nto.panel_classes = classes.size();
      model = ShapeModel(NeuralTailor(nto));
    } else if (o.architecture == "lstm_baseline") {
      LstmBaselineOptions lo = o.baseline;
      lo.panel_classes = classes.size();
      model = ShapeModel(LstmBaseline(lo));
    } else {
      throw std::invalid_argument("unknown architecture \"" + o.architecture + "\" (neuraltailor or lstm_baseline)");
    }
  }
  info.training_json = o.recipe_json;
  if (parallel) {  // the same start everywhere (the seeds make it so; this makes sure)
    std::vector<torch::Tensor> weights;
    for (auto& p : model.module().parameters()) weights.push_back(p.data());
    parallel->broadcast(weights);
  }

  torch::optim::Adam optimizer(model.module().parameters(), torch::optim::AdamOptions(o.max_lr));
  if (resume && fs::exists(checkpoint / "optimizer.pt")) torch::load(optimizer, (checkpoint / "optimizer.pt").string());

  std::mt19937_64 rng(o.seed);
  const long steps_per_epoch = long(balanced_batches(train, o.batch, rng).size());
  OneCycle schedule{o.max_lr, o.warmup, 25, 1e4, std::max(1L, steps_per_epoch * o.epochs)};
  std::unique_ptr<LossLog> log = writer ? std::make_unique<LossLog>(output) : nullptr;
  if (resume && log) log->restore(state.next_epoch);

  ShapeTrainingResult result;
  for (int epoch = state.next_epoch; epoch < o.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    std::mt19937_64 epoch_rng(o.seed * 1000003ull + std::uint64_t(epoch));  // the same batches on resume
    const auto batches = balanced_batches(train, o.batch, epoch_rng);
    model.module().train();
    // The points of each process's garments are drawn with a generator of its own.
    std::mt19937_64 point_rng(o.seed * 7919ull + std::uint64_t(epoch) * 104729ull +
                              std::uint64_t(parallel ? parallel->rank() : 0));
    torch::Tensor sums = torch::zeros({5}, torch::kFloat64);
    auto acc = sums.accessor<double, 1>();
    double lr = 0;
    for (const auto& idx : batches) {
      lr = schedule.at(state.step++);
      for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
      optimizer.zero_grad();
      const ShapeLosses l = batch_gradients(model, train, idx, info.stats, scale,
                                            PointDraw{o.points, o.jitter_cm, &point_rng}, epoch, o.loss, parallel);
      optimizer.step();
      const double w =
          parallel ? double(shard_of_batch(idx, parallel->rank(), parallel->world()).size()) : double(idx.size());
      acc[0] += w * value(l.total), acc[1] += w * value(l.edge), acc[2] += w * value(l.loop);
      acc[3] += w * value(l.placement), acc[4] += w * extra(l);
    }
    if (parallel) parallel->sum(sums);
    const ShapeLosses val = evaluate_losses(model, validation.empty() ? train : validation, info.stats, o.batch, epoch,
                                            o.points, scale, o.loss, parallel);
    const double n = double(train.size());
    EpochRecord r{epoch,
                  lr,
                  sums[0].item<double>() / n,
                  sums[1].item<double>() / n,
                  sums[2].item<double>() / n,
                  sums[3].item<double>() / n,
                  sums[4].item<double>() / n,
                  value(val.total),
                  seconds_since(t0)};
    state.train_seconds += r.seconds;
    state.next_epoch = epoch + 1;
    if (std::isfinite(r.validation_total) && r.validation_total < state.best_validation) {
      state.best_validation = r.validation_total;
      state.best_epoch = epoch;
      state.stale = 0;
      if (writer) model.save(output / "model", info);
    } else {
      ++state.stale;
    }
    if (!std::isfinite(r.train_total))
      throw std::runtime_error("training diverged at epoch " + std::to_string(epoch) + " (loss is not finite)");
    if (writer) {
      model.save(checkpoint / "model", info);
      torch::save(optimizer, (checkpoint / "optimizer.pt").string());
      save_state(checkpoint / "state.json", state);
      log->add(r);
    }
    if (o.progress && writer) {
      const double per_epoch = state.train_seconds / double(state.next_epoch);
      std::fprintf(stderr,
                   "epoch %d/%d  train %.4f (edge %.4f loop %.4f placement %.4f presence/rows %.4f)  validation %.4f  "
                   "best %.4f @%d  lr %.2e  %.1f s  left %s\n",
                   epoch + 1, o.epochs, r.train_total, r.train_edge, r.train_loop, r.train_placement, r.train_extra,
                   r.validation_total, state.best_validation, state.best_epoch + 1, lr, r.seconds,
                   clock_text(per_epoch * double(o.epochs - state.next_epoch)).c_str());
    }
    if (state.stale >= o.patience) {
      result.stopped_early = true;
      break;
    }
    // Out of time when any process is (their clocks differ a little).
    torch::Tensor late = torch::tensor({o.max_hours > 0 && state.train_seconds >= o.max_hours * 3600 ? 1.0 : 0.0});
    if (parallel) parallel->max(late);
    if (late.item<double>() > 0) {
      result.out_of_time = true;
      break;
    }
  }
  result.epochs_run = state.next_epoch;
  result.best_epoch = state.best_epoch;
  result.best_validation = state.best_validation;
  result.hours = state.train_seconds / 3600;
  return result;
}

}  // namespace nt::nn
