// Training and evaluation from the command line.

#include "apps/learn_commands.hpp"

#include "garment/atomic_file.hpp"
#include "nn/evaluate.hpp"
#include "nn/predict.hpp"
#include "nn/threads.hpp"
#include "nn/train_shape.hpp"
#include "nn/train_stitch.hpp"
#include "pipeline/config.hpp"
#include "pipeline/errors.hpp"
#include "pipeline/params.hpp"
#include "pipeline/pipeline.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

namespace fs = std::filesystem;

namespace nt {
namespace {

struct TrainConfig {
  fs::path data;
  std::string input, architecture, sizes;
  int points = 2000, epochs = 350, batch = 30, patience = 50, seed = 1, threads = 2;
  int stitch_epochs = 60, stitch_patience = 15;
  double max_lr = 0.002, max_hours = 0;

  void declare(Params& p) {
    p.add("data", &data, fs::path(), "Dataset folder with split.json (relative to this file)");
    p.add_choice("input", &input, "sim", {"sim", "scan_imitation"}, "Which mesh of each sample the clouds come from");
    p.add("points", &points, 2000, "Points per cloud, sampled by area").min(16);
    p.add_choice("architecture", &architecture, "neuraltailor", {"neuraltailor", "lstm_baseline", "lstm_baseline_tags"},
                 "The shape model");
    p.add_choice("sizes", &sizes, "paper", {"paper", "small", "tiny"},
                 "Layer sizes: the paper's, or smaller ones for quick runs and tests");
    p.add("epochs", &epochs, 350, "Epochs at most").min(1);
    p.add("batch", &batch, 30, "Garments per batch, balanced across types").min(1);
    p.add("max_lr", &max_lr, 0.002, "Peak learning rate of the one-cycle schedule").range(1e-6, 1);
    p.add("patience", &patience, 50, "Stop after this many epochs without validation improvement").min(1);
    p.add("max_hours", &max_hours, 0.0, "Stop the shape training after this many hours (0: no limit); resumable").min(0);
    p.add("seed", &seed, 1, "Random seed").min(0);
    p.add("threads", &threads, 2, "Torch threads").range(1, 256);
    p.add("stitch_epochs", &stitch_epochs, 60, "Epochs of the stitch model at most").min(1);
    p.add("stitch_patience", &stitch_patience, 15, "Stitch model: epochs without validation improvement").min(1);
  }
};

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

std::string recipe(const TrainConfig& c, const std::string& config_file, size_t train_count, size_t validation_count) {
  nlohmann::json j = {{"config", fs::absolute(config_file).string()}, {"data", fs::absolute(c.data).string()},
                      {"input", c.input}, {"points", c.points}, {"architecture", c.architecture}, {"sizes", c.sizes},
                      {"epochs", c.epochs}, {"batch", c.batch}, {"max_lr", c.max_lr}, {"patience", c.patience},
                      {"seed", c.seed}, {"threads", c.threads}, {"train_samples", train_count},
                      {"validation_samples", validation_count},
                      {"machine", std::to_string(std::thread::hardware_concurrency()) + " CPU threads"}};
  return j.dump();
}

void replace_folder(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::create_directories(to.parent_path());
  fs::copy(from, to, fs::copy_options::recursive);
}

}  // namespace

int train_command(const std::string& config, const std::string& output, const std::vector<std::string>& overrides) {
  const ConfigValue root = read_yaml(config);
  const ConfigValue* block = root.kind == ConfigValue::Kind::Map ? root.get("train") : nullptr;
  if (!block) throw ConfigError(root.where, "", "", "no 'train:' map of training options");
  TrainConfig c;
  Params params;
  c.declare(params);
  params.assign(*block, "train");
  for (const auto& text : overrides) {
    const Override o = parse_override(text);
    if (o.target != "train") throw ConfigError({"--set " + text}, "", "", "training options are set as train.<option>=value");
    ConfigValue v = parse_yaml(o.value, "--set", fs::current_path().string());
    v.where = SourceLocation{"--set " + text};
    params.assign(o.option, v, "train", v.where);
  }
  if (c.data.empty()) throw ConfigError(block->where, "train", "data", "the dataset folder is required");
  if (!fs::is_directory(c.data))
    throw ConfigError(block->get("data") ? block->get("data")->where : block->where, "train", "data",
                      "dataset folder \"" + c.data.string() + "\" does not exist");
  nn::configure_threads(c.threads);
  const auto start = std::chrono::steady_clock::now();

  nn::DataOptions data;
  data.root = c.data;
  data.input = c.input;
  data.points = c.points;
  const DatasetSplit split = nn::read_dataset_split(c.data);
  std::fprintf(stderr, "reading %zu training and %zu validation samples of %s\n", split.train.size(),
               split.validation.size(), c.data.c_str());
  const auto train = nn::load_samples(data, split.train);
  const auto validation = nn::load_samples(data, split.validation);

  nn::ShapeTrainingOptions so;
  so.architecture = c.architecture == "lstm_baseline_tags" ? "lstm_baseline" : c.architecture;
  so.baseline.stitch_tags = c.architecture == "lstm_baseline_tags";
  if (so.baseline.stitch_tags) so.baseline.decoder.edge_features = 8;
  scale_sizes(so.neuraltailor, c.sizes);
  scale_sizes(so.baseline, c.sizes);
  if (c.sizes != "paper") {
    const int64_t f = so.neuraltailor.encoder.out_features();
    so.neuraltailor.attention_hidden = {f, f};
  }
  so.epochs = c.epochs;
  so.batch = c.batch;
  so.max_lr = c.max_lr;
  so.patience = c.patience;
  so.max_hours = c.max_hours;
  so.seed = std::uint64_t(c.seed);
  so.recipe_json = recipe(c, config, train.size(), validation.size());
  const fs::path out(output);
  std::fprintf(stderr, "training the %s shape model (%s sizes)\n", so.architecture.c_str(), c.sizes.c_str());
  const nn::ShapeTrainingResult shape = nn::train_shape_model(so, train, validation, data.classes, out / "training" / "shape");
  replace_folder(out / "training" / "shape" / "model", out / "shape");
  std::fprintf(stderr, "shape model: best validation loss %.4f at epoch %d of %d (%.2f h)%s\n", shape.best_validation,
               shape.best_epoch + 1, shape.epochs_run, shape.hours,
               shape.out_of_time ? ", stopped by max_hours (run again to resume)" : shape.stopped_early ? ", stopped early" : "");

  nlohmann::json summary = {{"shape", {{"epochs_run", shape.epochs_run}, {"best_epoch", shape.best_epoch},
                                       {"best_validation_loss", shape.best_validation}, {"hours", shape.hours},
                                       {"stopped_early", shape.stopped_early}, {"out_of_time", shape.out_of_time}}}};
  if (!shape.out_of_time) {
    nn::ShapeModelInfo info;
    nn::ShapeModel model = nn::ShapeModel::load(out / "shape", &info);
    auto examples = [&](const std::vector<nn::TrainingSample>& samples) {
      std::vector<torch::Tensor> clouds;
      for (const auto& s : samples) clouds.push_back(s.points);
      const auto predictions = nn::predict_patterns(model, info, clouds);
      std::vector<nn::StitchExample> out_examples;
      for (size_t i = 0; i < samples.size(); ++i)
        out_examples.push_back(nn::label_prediction(samples[i].truth, predictions[i].pattern.pattern, samples[i].type));
      return out_examples;
    };
    std::fprintf(stderr, "training the stitch model on the shape model's predictions\n");
    nn::StitchTrainingOptions st;
    st.epochs = c.stitch_epochs;
    st.patience = c.stitch_patience;
    st.seed = std::uint64_t(c.seed);
    st.recipe_json = so.recipe_json;
    const nn::StitchTrainingResult stitch = nn::train_stitch_model(st, examples(train), examples(validation), out / "training" / "stitch");
    replace_folder(out / "training" / "stitch" / "model", out / "stitch");
    summary["stitch"] = {{"epochs_run", stitch.epochs_run}, {"best_epoch", stitch.best_epoch},
                         {"validation_precision", stitch.best.precision}, {"validation_recall", stitch.best.recall},
                         {"hours", stitch.hours}};
  }
  summary["recipe"] = nlohmann::json::parse(so.recipe_json);
  summary["wall_hours"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 3600;
  write_file_atomic(out / "training" / "summary.json", summary.dump(2) + "\n");
  std::fprintf(stderr, "model written to %s (shape/, stitch/; logs in training/)\n", output.c_str());
  return 0;
}

int eval_command(const std::string& model_dir, const std::string& dataset, const std::string& output,
                 const std::string& input_kind, int threads) {
  nn::configure_threads(threads);
  const fs::path dir(model_dir);
  nn::ShapeModelInfo info;
  nn::ShapeModel shape = nn::ShapeModel::load(fs::exists(dir / "shape") ? dir / "shape" : dir, &info);
  nn::StitchMlp stitch{nullptr};
  nn::StitchModelInfo stitch_info;
  if (fs::exists(dir / "stitch")) {
    nn::LoadedStitchMlp l = nn::load_stitch_mlp(dir / "stitch");
    stitch = l.model;
    stitch_info = l.info;
  }
  nn::DataOptions data;
  data.root = dataset;
  data.input = input_kind;
  data.classes = info.classes;
  const DatasetSplit split = nn::read_dataset_split(dataset);
  nn::Evaluation e;
  e.model = fs::absolute(dir).string();
  e.stitches = bool(stitch);
  for (const auto& [name, ids] : {std::make_pair(std::string("seen"), split.test), std::make_pair(std::string("unseen"), split.unseen)}) {
    if (ids.empty()) continue;
    const auto samples = nn::load_samples(data, ids);
    e.sets.push_back(nn::evaluate_set(name, shape, info, stitch ? &stitch : nullptr, stitch ? &stitch_info : nullptr, samples));
  }
  const std::string markdown = nn::evaluation_markdown(e);
  std::fputs(markdown.c_str(), stdout);
  if (!output.empty()) {
    fs::create_directories(output);
    write_file_atomic(fs::path(output) / "evaluation.md", markdown);
    write_file_atomic(fs::path(output) / "evaluation.json", nn::evaluation_json(e));
  }
  return 0;
}

}  // namespace nt
