#include "nn/train_shape.hpp"

#include "garment/atomic_file.hpp"
#include "nn/loss_log.hpp"
#include "nn/one_cycle.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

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
  nlohmann::json j = {{"next_epoch", s.next_epoch}, {"best_epoch", s.best_epoch}, {"stale", s.stale},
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

double extra(const ShapeLosses& l) {
  return value(l.tags.similarity) + value(l.tags.separation) + value(l.tags.free_class);
}

}  // namespace

ShapeLosses evaluate_losses(ShapeModel& model, const std::vector<TrainingSample>& samples, const Standardization& stats,
                            int batch, int epoch, const ShapeLossOptions& loss) {
  torch::NoGradGuard no_grad;
  model.module().eval();
  ShapeLosses mean;
  double total = 0, edge = 0, loop = 0, placement = 0, tags = 0;
  size_t count = 0;
  for (size_t i = 0; i < samples.size(); i += size_t(batch)) {
    std::vector<int> idx;
    for (size_t j = i; j < std::min(samples.size(), i + size_t(batch)); ++j) idx.push_back(int(j));
    const ShapeTargets targets = make_targets(batch_tensors(samples, idx), stats);
    const ShapeLosses l = shape_losses(model.forward(batch_points(samples, idx, stats)), targets, epoch, loss);
    const double w = double(idx.size());
    total += w * value(l.total), edge += w * value(l.edge), loop += w * value(l.loop);
    placement += w * value(l.placement), tags += w * extra(l);
    count += idx.size();
  }
  const double n = std::max<double>(1, double(count));
  mean.total = torch::tensor(total / n), mean.edge = torch::tensor(edge / n), mean.loop = torch::tensor(loop / n);
  mean.placement = torch::tensor(placement / n);
  mean.tags.similarity = torch::tensor(tags / n);
  return mean;
}

ShapeTrainingResult train_shape_model(const ShapeTrainingOptions& o, const std::vector<TrainingSample>& train,
                                      const std::vector<TrainingSample>& validation, const PanelClasses& classes,
                                      const fs::path& output) {
  if (train.empty()) throw std::invalid_argument("no training samples");
  fs::create_directories(output);
  const fs::path checkpoint = output / "checkpoint";
  torch::manual_seed(o.seed);

  ShapeModelInfo info;
  info.classes = classes;
  ShapeModel model;
  State state;
  const bool resume = fs::exists(checkpoint / "state.json");
  if (resume) {
    model = ShapeModel::load(checkpoint / "model", &info);
    state = load_state(checkpoint / "state.json");
    if (model.architecture() != o.architecture)
      throw std::runtime_error(checkpoint.string() + ": holds a " + model.architecture() + " model, not " + o.architecture);
  } else {
    std::vector<PatternTensors> tensors;
    std::vector<torch::Tensor> clouds;
    for (const auto& s : train) {
      tensors.push_back(s.tensors);
      clouds.push_back(s.points);
    }
    info.stats = fit_standardization(tensors, clouds);  // from the training set only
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

  torch::optim::Adam optimizer(model.module().parameters(), torch::optim::AdamOptions(o.max_lr));
  if (resume && fs::exists(checkpoint / "optimizer.pt")) torch::load(optimizer, (checkpoint / "optimizer.pt").string());

  std::mt19937_64 rng(o.seed);
  const long steps_per_epoch = long(balanced_batches(train, o.batch, rng).size());
  OneCycle schedule{o.max_lr, o.warmup, 25, 1e4, std::max(1L, steps_per_epoch * o.epochs)};
  LossLog log(output);
  if (resume) log.restore(state.next_epoch);

  ShapeTrainingResult result;
  for (int epoch = state.next_epoch; epoch < o.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    std::mt19937_64 epoch_rng(o.seed * 1000003ull + std::uint64_t(epoch));  // the same batches on resume
    const auto batches = balanced_batches(train, o.batch, epoch_rng);
    model.module().train();
    double sums[5] = {0, 0, 0, 0, 0};
    double lr = 0;
    for (const auto& idx : batches) {
      lr = schedule.at(state.step++);
      for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
      const ShapeTargets targets = make_targets(batch_tensors(train, idx), info.stats);
      const ShapeLosses l = shape_losses(model.forward(batch_points(train, idx, info.stats)), targets, epoch, o.loss);
      optimizer.zero_grad();
      l.total.backward();
      optimizer.step();
      const double w = double(idx.size());
      sums[0] += w * value(l.total), sums[1] += w * value(l.edge), sums[2] += w * value(l.loop);
      sums[3] += w * value(l.placement), sums[4] += w * extra(l);
    }
    const ShapeLosses val = evaluate_losses(model, validation.empty() ? train : validation, info.stats, o.batch, epoch, o.loss);
    const double n = double(train.size());
    EpochRecord r{epoch, lr, sums[0] / n, sums[1] / n, sums[2] / n, sums[3] / n, sums[4] / n, value(val.total), seconds_since(t0)};
    state.train_seconds += r.seconds;
    state.next_epoch = epoch + 1;
    if (std::isfinite(r.validation_total) && r.validation_total < state.best_validation) {
      state.best_validation = r.validation_total;
      state.best_epoch = epoch;
      state.stale = 0;
      model.save(output / "model", info);
    } else {
      ++state.stale;
    }
    if (!std::isfinite(r.train_total)) throw std::runtime_error("training diverged at epoch " + std::to_string(epoch) + " (loss is not finite)");
    model.save(checkpoint / "model", info);
    torch::save(optimizer, (checkpoint / "optimizer.pt").string());
    save_state(checkpoint / "state.json", state);
    log.add(r);
    if (o.progress) {
      const double per_epoch = state.train_seconds / double(state.next_epoch);
      std::fprintf(stderr, "epoch %d/%d  train %.4f (edge %.4f loop %.4f placement %.4f%s)  validation %.4f  best %.4f @%d  lr %.2e  %.1f s  left %s\n",
                   epoch + 1, o.epochs, r.train_total, r.train_edge, r.train_loop, r.train_placement,
                   r.train_extra > 0 ? (" tags " + std::to_string(r.train_extra)).c_str() : "", r.validation_total,
                   state.best_validation, state.best_epoch + 1, lr, r.seconds,
                   clock_text(per_epoch * double(o.epochs - state.next_epoch)).c_str());
    }
    if (state.stale >= o.patience) {
      result.stopped_early = true;
      break;
    }
    if (o.max_hours > 0 && state.train_seconds >= o.max_hours * 3600) {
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
