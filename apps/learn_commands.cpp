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

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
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

// The `key:` map of a command's config file, assigned to the options `c` declares.
template <class Config>
const ConfigValue& assign_block(const ConfigValue& root, const std::string& key, const std::string& what, Config& c,
                                Params& params) {
  const ConfigValue* block = root.kind == ConfigValue::Kind::Map ? root.get(key) : nullptr;
  if (!block) throw ConfigError(root.where, "", "", "no '" + key + ":' map of " + what);
  c.declare(params);
  params.assign(*block, key);
  return *block;
}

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
  TrainConfig c;
  Params params;
  const ConfigValue* block = &assign_block(root, "train", "training options", c, params);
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

namespace {

struct EvalModels {
  nn::ShapeModel shape;
  nn::ShapeModelInfo info;
  nn::StitchMlp stitch{nullptr};
  nn::StitchModelInfo stitch_info;
  fs::path dir;
};

EvalModels load_eval_models(const fs::path& dir) {
  EvalModels m;
  m.dir = dir;
  m.shape = nn::ShapeModel::load(fs::exists(dir / "shape") ? dir / "shape" : dir, &m.info);
  if (fs::exists(dir / "stitch")) {
    nn::LoadedStitchMlp l = nn::load_stitch_mlp(dir / "stitch");
    m.stitch = l.model;
    m.stitch_info = l.info;
  }
  return m;
}

using SampleSets = std::vector<std::pair<std::string, std::vector<nn::TrainingSample>>>;

// The test samples of the seen types and the unseen types, sampled with as many
// points as the model was trained with.
SampleSets load_eval_sets(const fs::path& dataset, const std::string& input_kind, const nn::ShapeModelInfo& info,
                          bool validation = false) {
  nn::DataOptions data;
  data.root = dataset;
  data.input = input_kind;
  data.classes = info.classes;
  data.points = nn::training_points(info);
  const DatasetSplit split = nn::read_dataset_split(dataset);
  SampleSets sets;
  if (validation) {
    sets.emplace_back("validation", nn::load_samples(data, split.validation));
    return sets;
  }
  for (const auto& [name, ids] : {std::make_pair(std::string("seen"), split.test), std::make_pair(std::string("unseen"), split.unseen)})
    if (!ids.empty()) sets.emplace_back(name, nn::load_samples(data, ids));
  if (sets.empty()) throw std::runtime_error(dataset.string() + ": split.json lists no test or unseen samples");
  return sets;
}

nn::Evaluation evaluate(EvalModels& m, const SampleSets& sets, const nn::EvaluationOptions& o) {
  nn::Evaluation e;
  e.model = fs::absolute(m.dir).string();
  e.stitches = bool(m.stitch);
  for (const auto& [name, samples] : sets)
    e.sets.push_back(nn::evaluate_set(name, m.shape, m.info, m.stitch ? &m.stitch : nullptr,
                                      m.stitch ? &m.stitch_info : nullptr, samples, o));
  return e;
}

struct SweepConfig {
  fs::path model;
  std::string mesh;
  std::vector<double> sigmas;
  bool symmetry = true;
  int seed = 0;
  double padding_tolerance = 0.1;

  void declare(Params& p) {
    p.add("model", &model, fs::path(), "Model folder (relative to this file)");
    p.add_choice("mesh", &mesh, "sim", {"sim", "scan_imitation"}, "Which mesh of each sample the clouds come from");
    p.add("noise_sigma_cm", &sigmas, {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0},
          "Gaussian noise levels (sigma, cm) to evaluate at");
    p.add("symmetry", &symmetry, true, "Apply post.symmetry to the predictions");
    p.add("seed", &seed, 0, "Seed of the noise").min(0);
    p.add("padding_tolerance", &padding_tolerance, 0.1,
          "A predicted edge row within this of the padding row (standardized units) is padding").min(0);
  }
};

// Panel L2 and #Panels against sigma, one line per set.
std::string sweep_svg(const std::vector<double>& sigmas, const std::vector<nn::Evaluation>& runs, const std::string& title) {
  const double W = 420, H = 320, left = 60, right = 15, top = 40, bottom = 45;
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 2 * W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double x_max = std::max(1e-9, *std::max_element(sigmas.begin(), sigmas.end()));
  for (int chart = 0; chart < 2; ++chart) {
    auto metric = [&](const MetricsSummary& m) { return chart == 0 ? m.panel_l2_cm : 100 * m.panel_count_accuracy; };
    double hi = chart == 0 ? 1 : 100;
    for (const auto& r : runs)
      for (const auto& set : r.sets) hi = std::max(hi, metric(set.overall));
    hi = chart == 0 ? std::ceil(hi * 1.1) : 100;
    const double ox = chart * W;
    auto x = [&](double v) { return ox + left + (W - left - right) * v / x_max; };
    auto y = [&](double v) { return top + (H - top - bottom) * (1 - v / hi); };
    s << "<text x=\"" << ox + W / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << title << ": "
      << (chart == 0 ? "Panel L2 (cm)" : "#Panels (%)") << "</text>\n";
    for (int t = 0; t <= 4; ++t) {
      const double v = hi * t / 4;
      s << "<line x1=\"" << x(0) << "\" x2=\"" << x(x_max) << "\" y1=\"" << y(v) << "\" y2=\"" << y(v)
        << "\" stroke=\"#ddd\"/><text x=\"" << x(0) - 6 << "\" y=\"" << y(v) + 4 << "\" text-anchor=\"end\">" << v << "</text>\n";
    }
    for (double v : sigmas)
      s << "<text x=\"" << x(v) << "\" y=\"" << H - bottom + 16 << "\" text-anchor=\"middle\" font-size=\"10\">" << v << "</text>\n";
    s << "<text x=\"" << x(x_max / 2) << "\" y=\"" << H - 8 << "\" text-anchor=\"middle\">noise sigma (cm)</text>\n";
    for (size_t k = 0; k < runs.front().sets.size(); ++k) {
      const char* colour = colours[k % 3];
      s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
      for (size_t i = 0; i < runs.size(); ++i) s << x(sigmas[i]) << "," << y(metric(runs[i].sets[k].overall)) << " ";
      s << "\"/>\n<text x=\"" << ox + W - right - 60 << "\" y=\"" << top + 15 + 16 * double(k) << "\" fill=\"" << colour
        << "\">" << runs.front().sets[k].name << "</text>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace

int eval_command(const EvalArgs& a) {
  nn::configure_threads(a.threads);
  EvalModels m = load_eval_models(a.model_dir);
  const SampleSets sets = load_eval_sets(a.dataset, a.input_kind, m.info, a.validation);
  nn::EvaluationOptions o;
  o.reading.padding_tolerance = a.padding_tolerance;
  o.symmetry = a.symmetry;
  o.noise_sigma_cm = a.noise_sigma_cm;
  const nn::Evaluation e = evaluate(m, sets, o);
  const std::string markdown = nn::evaluation_markdown(e);
  std::fputs(markdown.c_str(), stdout);
  if (!a.output.empty()) {
    fs::create_directories(a.output);
    write_file_atomic(fs::path(a.output) / "evaluation.md", markdown);
    write_file_atomic(fs::path(a.output) / "evaluation.json", nn::evaluation_json(e));
  }
  return 0;
}

int sweep_command(const std::string& config, const std::string& dataset, const std::string& output, int threads) {
  const ConfigValue root = read_yaml(config);
  SweepConfig c;
  Params params;
  const ConfigValue* block = &assign_block(root, "sweep", "sweep options", c, params);
  if (c.model.empty()) throw ConfigError(block->where, "sweep", "model", "the model folder is required");
  if (!fs::is_directory(c.model))
    throw ConfigError(block->get("model")->where, "sweep", "model", "model folder \"" + c.model.string() + "\" does not exist");
  if (c.sigmas.empty()) throw ConfigError(block->where, "sweep", "noise_sigma_cm", "needs at least one noise level");
  for (double v : c.sigmas)
    if (!(v >= 0)) throw ConfigError(block->get("noise_sigma_cm")->where, "sweep", "noise_sigma_cm", "noise levels must be >= 0");
  nn::configure_threads(threads);
  EvalModels m = load_eval_models(c.model);
  const SampleSets sets = load_eval_sets(dataset, c.mesh, m.info);
  std::vector<nn::Evaluation> runs;
  std::ostringstream csv, md;
  csv << "sigma_cm,set,patterns,panel_l2_cm,panels_pct,edges_pct,rotation_l2,translation_l2_cm,stitch_precision_pct,"
         "stitch_recall_pct\n";
  md << "| sigma (cm) | set | patterns | Panel L2 (cm) | #Panels | #Edges | Rot L2 | Transl L2 (cm) | stitch P | stitch R |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < c.sigmas.size(); ++i) {
    nn::EvaluationOptions o;
    o.noise_sigma_cm = c.sigmas[i];
    o.seed = std::uint64_t(c.seed);
    o.symmetry = c.symmetry;
    o.reading.padding_tolerance = c.padding_tolerance;
    runs.push_back(evaluate(m, sets, o));
    for (const auto& set : runs.back().sets) {
      const MetricsSummary& s = set.overall;
      char line[512];
      std::snprintf(line, sizeof line, "%g,%s,%d,%.4f,%.2f,%.2f,%.4f,%.4f,%.2f,%.2f\n", c.sigmas[i], set.name.c_str(),
                    s.patterns, s.panel_l2_cm, 100 * s.panel_count_accuracy, 100 * s.edge_count_accuracy, s.rotation_l2,
                    s.translation_l2_cm, 100 * s.stitch_precision, 100 * s.stitch_recall);
      csv << line;
      std::snprintf(line, sizeof line, "| %g | %s | %d | %.2f | %.1f %% | %.1f %% | %.3f | %.2f | %.1f %% | %.1f %% |\n",
                    c.sigmas[i], set.name.c_str(), s.patterns, s.panel_l2_cm, 100 * s.panel_count_accuracy,
                    100 * s.edge_count_accuracy, s.rotation_l2, s.translation_l2_cm, 100 * s.stitch_precision,
                    100 * s.stitch_recall);
      md << line;
    }
    std::fprintf(stderr, "sigma %g cm done (%zu/%zu, %.0f s)\n", c.sigmas[i], i + 1, c.sigmas.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const fs::path out(output);
  fs::create_directories(out);
  write_file_atomic(out / "sweep.csv", csv.str());
  write_file_atomic(out / "sweep.md", md.str());
  write_file_atomic(out / "sweep.svg", sweep_svg(c.sigmas, runs, c.mesh == "sim" ? "noise" : "scan imitation + noise"));
  std::fputs(md.str().c_str(), stdout);
  std::fprintf(stderr, "written %s/sweep.csv, sweep.md, sweep.svg\n", output.c_str());
  return 0;
}

}  // namespace nt
