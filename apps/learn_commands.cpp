// SPDX-License-Identifier: BSD-3-Clause
// Training and evaluation from the command line.

#include "apps/learn_commands.hpp"

#include "garment/chart.hpp"
#include "garment/atomic_file.hpp"
#include "garment/dataset.hpp"
#include "garment/metrics.hpp"
#include "garment/panel_classes.hpp"
#include "garment/specification.hpp"
#include "nn/distributed.hpp"
#include "nn/evaluate.hpp"
#include "nn/point_placement.hpp"
#include "nn/predict.hpp"
#include "nn/threads.hpp"
#include "nn/train_shape.hpp"
#include "nn/train_stitch.hpp"
#include "pipeline/config.hpp"
#include "pipeline/errors.hpp"
#include "pipeline/params.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/section.hpp"
#include "pipeline/runner.hpp"

#include <unistd.h>

#include <ATen/CPUGeneratorImpl.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <numeric>
#include <chrono>
#include <cmath>
#include <sstream>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <thread>

namespace fs = std::filesystem;

namespace nt {
namespace {

struct TrainConfig {
  fs::path data, init;
  std::string input, architecture, sizes;
  int points = 2000, dense_points = 0, epochs = 350, batch = 30, patience = 50, seed = 1, threads = 2;
  int stitch_epochs = 60, stitch_patience = 15;
  double max_lr = 0.002, max_hours = 0, jitter_cm = 0.1, stitch_noise_cm = 0.3, outfits = 0, parts = 0;
  double part_min_kept = 0.5, outfit_part_min_kept = 0.5;
  bool outfit_parts = false, stitch_only = false;
  int stitch_inputs = nn::kEdgeInputs;

  void declare(Params& p) {
    p.add("data", &data, fs::path(), "Dataset folder with split.json (relative to this file)");
    p.add_choice("input", &input, "sim", {"sim", "scan_imitation"}, "Which mesh of each sample the clouds come from");
    p.add("points", &points, 2000, "Points per cloud the network sees, drawn afresh every epoch").min(16);
    p.add("dense_points", &dense_points, 0,
          "Points sampled by area and cached per garment to draw from (0: 8 x points)")
        .min(0);
    p.add("jitter_cm", &jitter_cm, 0.1, "Gaussian jitter of the training points, cm").range(0, 10);
    p.add("outfits", &outfits, 0.0,
          "Outfits (two training garments worn together, nn/training_data.hpp) added to the shape model's "
          "training garments, as a share of their number (0: none)")
        .range(0, 4);
    p.add("parts", &parts, 0.0,
          "Parts (training garments with a component taken away, such as a jacket without its sleeves; "
          "nn/training_data.hpp) added to the training garments of both models, as a share of their number "
          "(0: none)")
        .range(0, 4);
    p.add("part_min_kept", &part_min_kept, 0.5,
          "A part keeps at least this share of its garment's mesh area (lower: also a bodice without its "
          "trousers or skirt)")
        .range(0.05, 1);
    p.add("outfit_parts", &outfit_parts, false,
          "Outfits may also pair parts, with garments or with each other (a bodice without its trousers over "
          "waistband trousers), not only whole training garments");
    p.add("outfit_part_min_kept", &outfit_part_min_kept, 0.5,
          "With outfit_parts: the parts that outfits pair, drawn apart from those trained on alone, keep at least "
          "this share of their garment's area (lower than part_min_kept: a bodice is worn in outfits, never alone, "
          "where it would have a sleeveless tee's classes in another shape)")
        .range(0.05, 1);
    p.add("stitch_noise_cm", &stitch_noise_cm, 0.3,
          "The stitch model also learns from predictions on clouds with this much Gaussian noise (0: clean only)")
        .range(0, 10);
    p.add_choice("architecture", &architecture, "neuraltailor", {"neuraltailor", "lstm_baseline", "lstm_baseline_tags"},
                 "The shape model");
    p.add_choice("sizes", &sizes, "paper", {"paper", "small", "tiny"},
                 "Layer sizes: the paper's, or smaller ones for quick runs and tests");
    p.add("epochs", &epochs, 350, "Epochs at most").min(1);
    p.add("batch", &batch, 30, "Garments per batch, balanced across types").min(1);
    p.add("max_lr", &max_lr, 0.002, "Peak learning rate of the one-cycle schedule").range(1e-6, 1);
    p.add("patience", &patience, 50, "Stop after this many epochs without validation improvement").min(1);
    p.add("max_hours", &max_hours, 0.0, "Stop the shape training after this many hours (0: no limit); resumable")
        .min(0);
    p.add("seed", &seed, 1, "Random seed").min(0);
    p.add("init", &init, fs::path(),
          "Start from this model folder's shape model, its weights and statistics (fine-tuning; relative to this "
          "file); empty: new weights");
    p.add("threads", &threads, 2, "Torch threads").range(1, 256);
    p.add("stitch_epochs", &stitch_epochs, 60, "Epochs of the stitch model at most").min(1);
    p.add("stitch_patience", &stitch_patience, 15, "Stitch model: epochs without validation improvement").min(1);
    p.add("stitch_inputs", &stitch_inputs, nn::kEdgeInputs,
          "The stitch model's inputs per edge pair: 16 (both edges' ends and curvature) or 20 (and their lengths, "
          "how much those differ, and how far apart the edges lie)")
        .range(nn::kEdgeInputs, nn::kGeometryInputs);
    p.add("stitch_only", &stitch_only, false,
          "Train only the stitch model, on the predictions of init's shape model, which is kept as it is "
          "(one process)");
  }
};

std::string recipe(const TrainConfig& c, const std::string& config_file, size_t train_count, size_t validation_count,
                   int processes) {
  nlohmann::json j = {{"config", fs::absolute(config_file).string()},
                      {"data", fs::absolute(c.data).string()},
                      {"input", c.input},
                      {"points", c.points},
                      {"architecture", c.architecture},
                      {"sizes", c.sizes},
                      {"epochs", c.epochs},
                      {"batch", c.batch},
                      {"max_lr", c.max_lr},
                      {"patience", c.patience},
                      {"seed", c.seed},
                      {"threads", c.threads},
                      {"train_samples", train_count},
                      {"validation_samples", validation_count},
                      {"processes", processes},
                      {"jitter_cm", c.jitter_cm},
                      {"outfits", c.outfits},
                      {"parts", c.parts},
                      {"part_min_kept", c.part_min_kept},
                      {"outfit_parts", c.outfit_parts},
                      {"outfit_part_min_kept", c.outfit_part_min_kept},
                      {"dense_points", c.dense_points},
                      {"stitch_inputs", c.stitch_inputs},
                      {"stitch_only", c.stitch_only},
                      {"init", c.init.empty() ? std::string() : fs::absolute(c.init).string()},
                      {"machine", std::to_string(std::thread::hardware_concurrency()) + " CPU threads"}};
  return j.dump();
}

// "N kinds: a, b, ..." of a list of outfits or parts (their types after "outfit:" or "part:").
std::string sample_kinds(const std::vector<nn::TrainingSample>& samples) {
  std::set<std::string> kinds;
  for (const auto& o : samples) kinds.insert(o.type.substr(o.type.find(':') + 1));
  std::string list = std::to_string(kinds.size()) + " kinds:";
  for (const auto& k : kinds) list += " " + k + (k == *kinds.rbegin() ? "" : ",");
  return list;
}

void replace_folder(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::create_directories(to.parent_path());
  fs::copy(from, to, fs::copy_options::recursive);
}

}  // namespace

int train_command(const std::string& config, const std::string& output, const std::vector<std::string>& overrides,
                  int nproc, const std::vector<std::string>& argv) {
  const ConfigValue root = read_yaml(config);
  TrainConfig c;
  Params params;
  const ConfigValue* block = &assign_section(root, "train", "training options", c, params);
  for (const auto& text : overrides) {
    const Override o = parse_override(text);
    if (o.target != "train")
      throw ConfigError({"--set " + text}, "", "", "training options are set as train.<option>=value");
    ConfigValue v = parse_yaml(o.value, "--set", fs::current_path().string());
    v.where = SourceLocation{"--set " + text};
    params.assign(o.option, v, "train:", v.where);
  }
  if (c.data.empty()) throw ConfigError(block->where, "train:", "data", "the dataset folder is required");
  if (!fs::is_directory(c.data))
    throw ConfigError(block->get("data") ? block->get("data")->where : block->where, "train:", "data",
                      "dataset folder \"" + c.data.string() + "\" does not exist");
  if (!c.init.empty() && !fs::is_directory(c.init / "shape"))
    throw ConfigError(block->get("init") ? block->get("init")->where : block->where, "train:", "init",
                      "\"" + c.init.string() + "\" is not a model folder (it has no shape/)");
  if (c.stitch_inputs != nn::kEdgeInputs && c.stitch_inputs != nn::kGeometryInputs)
    throw ConfigError(block->get("stitch_inputs") ? block->get("stitch_inputs")->where : block->where, "train:",
                      "stitch_inputs", "must be 16 or 20");
  if (c.stitch_only && c.init.empty())
    throw ConfigError(block->where, "train:", "stitch_only", "needs init: the model whose shape model is kept");
  nn::configure_threads(c.threads);
  const auto start = std::chrono::steady_clock::now();
  std::vector<int> workers;
  if (c.stitch_only && nproc > 1) {
    std::fprintf(stderr, "stitch_only: the stitch model trains in one process (--nproc %d ignored)\n", nproc);
    nproc = 1;
  }
  if (nproc > 1 && !std::getenv("RANK")) {
    std::vector<std::string> args;
    for (size_t i = 0; i < argv.size(); ++i) {
      if (argv[i] == "--nproc") {
        ++i;
        continue;
      }
      args.push_back(argv[i]);
    }
    workers = nn::spawn_local_workers(nproc, args);
    std::fprintf(stderr, "data-parallel training: %d processes on this machine (MASTER_PORT %s)\n", nproc,
                 std::getenv("MASTER_PORT"));
  }
  const std::unique_ptr<nn::DataParallel> parallel = nn::DataParallel::from_environment();
  const bool writer = !parallel || parallel->rank() == 0;

  nn::DataOptions data;
  data.root = c.data;
  data.input = c.input;
  data.points = c.points;
  data.dense_points = c.dense_points;
  const DatasetSplit split = nn::read_dataset_split(c.data);
  std::fprintf(stderr, "reading %zu training and %zu validation samples of %s\n", split.train.size(),
               split.validation.size(), c.data.c_str());
  nn::DataOptions train_data = data;
  const bool outfit_parts = c.outfits > 0 && c.outfit_parts;
  train_data.point_slots = c.parts > 0 || outfit_parts;
  std::vector<nn::TrainingSample> train = nn::load_samples(train_data, split.train);
  const auto validation = nn::load_samples(data, split.validation);
  // Parts are garments with their own seams: both models learn from them
  // (added after the outfits, which pair single garments and, with
  // outfit_parts, parts drawn for them alone).
  nn::PresenceGroups groups;
  if (train_data.point_slots) groups = nn::fit_presence_groups(train);
  std::vector<nn::TrainingSample> parts;
  if (c.parts > 0) {
    const int count = int(std::lround(c.parts * double(train.size())));
    parts = nn::part_samples(train, count, groups, data, std::uint64_t(c.seed) + 11, c.part_min_kept);
    if (writer && parts.empty())
      std::fprintf(stderr, "warning: parts: no training garment has a component that can be taken away\n");
    else if (writer)
      std::fprintf(stderr, "adding %zu parts of training garments (%s)\n", parts.size(), sample_kinds(parts).c_str());
  }
  // The shape model also learns from outfits; the stitch model learns from
  // single garments and parts, whose seams it is asked for.
  std::vector<nn::TrainingSample> shape_train = train;
  if (c.outfits > 0 && !c.stitch_only) {
    const int count = int(std::lround(c.outfits * double(train.size())));
    std::vector<nn::TrainingSample> wearers;  // with outfit_parts: the training garments and parts for outfits
    if (outfit_parts) {
      const std::vector<nn::TrainingSample> worn =
          nn::part_samples(train, count, groups, data, std::uint64_t(c.seed) + 13, c.outfit_part_min_kept);
      if (writer)
        std::fprintf(stderr, "outfits may pair %zu parts of training garments (%s)\n", worn.size(),
                     sample_kinds(worn).c_str());
      wearers = train;
      wearers.insert(wearers.end(), worn.begin(), worn.end());
    }
    std::vector<nn::TrainingSample> outfits =
        nn::outfit_samples(outfit_parts ? wearers : train, count, data, std::uint64_t(c.seed) + 7);
    if (writer && outfits.empty())
      std::fprintf(stderr, "warning: outfits: no two garment types of the set can be worn together\n");
    else if (writer)
      std::fprintf(stderr, "adding %zu outfits of two training %s (%s)\n", outfits.size(),
                   outfit_parts ? "garments or parts" : "garments", sample_kinds(outfits).c_str());
    shape_train.insert(shape_train.end(), std::make_move_iterator(outfits.begin()), std::make_move_iterator(outfits.end()));
  }
  shape_train.insert(shape_train.end(), parts.begin(), parts.end());
  train.insert(train.end(), std::make_move_iterator(parts.begin()), std::make_move_iterator(parts.end()));

  nn::ShapeTrainingOptions so;
  nn::choose_architecture(so, c.architecture, c.sizes);
  so.points = c.points;
  so.jitter_cm = c.jitter_cm;
  so.epochs = c.epochs;
  so.batch = c.batch;
  so.max_lr = c.max_lr;
  so.patience = c.patience;
  so.max_hours = c.max_hours;
  so.seed = std::uint64_t(c.seed);
  if (!c.init.empty()) so.init = c.init / "shape";
  so.recipe_json = recipe(c, config, shape_train.size(), validation.size(), parallel ? parallel->world() : 1);
  so.parallel = parallel.get();
  so.progress = writer;
  const fs::path out(output);
  nn::ShapeTrainingResult shape;
  nlohmann::json summary;
  if (c.stitch_only) {
    replace_folder(c.init / "shape", out / "shape");
    std::fprintf(stderr, "stitch_only: the shape model of %s, kept as it is\n", c.init.c_str());
    summary["shape"] = {{"from", fs::absolute(c.init / "shape").string()}};
  } else {
    if (writer)
      std::fprintf(stderr, "training the %s shape model (%s sizes)\n", so.architecture.c_str(), c.sizes.c_str());
    shape = nn::train_shape_model(so, shape_train, validation, data.classes, out / "training" / "shape");
    if (!writer) return 0;  // the other ranks' work ends with the shape model
    if (nn::wait_for_workers(workers) > 0) throw std::runtime_error("a data-parallel training process failed");
    replace_folder(out / "training" / "shape" / "model", out / "shape");
    std::fprintf(stderr, "shape model: best validation loss %.4f at epoch %d of %d (%.2f h)%s\n", shape.best_validation,
                 shape.best_epoch + 1, shape.epochs_run, shape.hours,
                 shape.out_of_time     ? ", stopped by max_hours (run again to resume)"
                 : shape.stopped_early ? ", stopped early"
                                       : "");
    summary["shape"] = {{"epochs_run", shape.epochs_run},
                        {"best_epoch", shape.best_epoch},
                        {"best_validation_loss", shape.best_validation},
                        {"hours", shape.hours},
                        {"stopped_early", shape.stopped_early},
                        {"out_of_time", shape.out_of_time}};
  }
  if (!shape.out_of_time) {
    nn::ShapeModelInfo info;
    nn::ShapeModel model = nn::ShapeModel::load(out / "shape", &info);
    // The predictions read as inference reads them, from the clouds evaluation
    // uses and (for training) from other draws of the points with noise.
    auto examples = [&](const std::vector<nn::TrainingSample>& samples, bool noisy_too) {
      std::vector<nn::StitchExample> out_examples;
      torch::Generator noise = at::detail::createCPUGenerator(std::uint64_t(c.seed));
      for (int pass = 0; pass < (noisy_too && c.stitch_noise_cm > 0 ? 2 : 1); ++pass) {
        std::vector<torch::Tensor> clouds;
        for (const auto& s : samples) {
          torch::Tensor cloud = nn::fixed_points(s, c.points);
          if (pass == 1) {
            const int64_t rest = s.points.size(0) - c.points;
            cloud = rest >= c.points ? s.points.narrow(0, c.points, c.points) : cloud;
            cloud = cloud + c.stitch_noise_cm * torch::randn(cloud.sizes(), noise, cloud.options());
          }
          clouds.push_back(cloud);
        }
        const auto predictions = nn::predict_patterns(model, info, clouds);
        for (size_t i = 0; i < samples.size(); ++i)
          out_examples.push_back(
              nn::label_prediction(samples[i].truth, predictions[i].pattern.pattern, samples[i].type));
      }
      return out_examples;
    };
    std::fprintf(stderr, "training the stitch model on the shape model's predictions\n");
    nn::StitchTrainingOptions st;
    st.epochs = c.stitch_epochs;
    st.patience = c.stitch_patience;
    st.seed = std::uint64_t(c.seed);
    st.recipe_json = so.recipe_json;
    st.inputs = c.stitch_inputs;
    const nn::StitchTrainingResult stitch =
        nn::train_stitch_model(st, examples(train, true), examples(validation, false), out / "training" / "stitch");
    replace_folder(out / "training" / "stitch" / "model", out / "stitch");
    summary["stitch"] = {{"epochs_run", stitch.epochs_run},
                         {"best_epoch", stitch.best_epoch},
                         {"validation_precision", stitch.best.precision},
                         {"validation_recall", stitch.best.recall},
                         {"threshold", stitch.threshold},
                         {"hours", stitch.hours}};
  }
  summary["recipe"] = nlohmann::json::parse(so.recipe_json);
  summary["wall_hours"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 3600;
  write_file_atomic(out / "training" / "summary.json", summary.dump(2) + "\n");
  std::fprintf(stderr, "model written to %s (shape/, stitch/; logs in training/)\n", output.c_str());
  return 0;
}

namespace {

// One evaluation: the pipeline of `config` (the nn stages pointed at the model)
// run over the test samples of the seen types and the unseen types, and the
// metrics computed from the specification.json files it writes: what `run`
// gives a user, measured.
struct EvalPlan {
  fs::path config, model, dataset, output;
  std::string mesh = "sim";
  double noise_sigma_cm = 0;
  int seed = 0, threads = 1, batch = 1;
  bool validation = false, drape = false;
  std::vector<std::string> overrides;
};

struct EvalSample {
  std::string set, id, type;
  fs::path mesh, truth;
};

std::vector<EvalSample> eval_samples(const EvalPlan& plan) {
  const DatasetSplit split = nn::read_dataset_split(plan.dataset);
  std::vector<std::pair<std::string, const std::vector<std::string>*>> sets;
  if (plan.validation)
    sets.emplace_back("validation", &split.validation);
  else
    sets = {{"seen", &split.test}, {"unseen", &split.unseen}};
  std::vector<EvalSample> out;
  for (const auto& [name, ids] : sets)
    for (const std::string& id : *ids) {
      const DatasetSample sample{garment_type_of_folder(fs::path(id).parent_path().string()), id, plan.dataset / id};
      out.push_back({name, id, sample.type, plan.mesh == "scan_imitation" ? sample.scan_mesh() : sample.sim_mesh(),
                     sample.specification()});
    }
  if (out.empty())
    throw std::runtime_error(plan.dataset.string() + ": split.json lists no " +
                             (plan.validation ? "validation" : "test or unseen") + " samples");
  return out;
}

// The config's pipeline with the nn stages pointed at the model and, for a noise
// level, noise.gaussian inserted after pcl.resample.
Pipeline eval_pipeline(const EvalPlan& plan) {
  ConfigValue root = read_yaml(plan.config);
  ConfigValue* list = nullptr;
  for (auto& f : root.fields)
    if (f.key == "pipeline" && f.value.kind == ConfigValue::Kind::List) list = &f.value;
  if (!list) throw ConfigError(root.where, "", "", "no 'pipeline:' list of stages to evaluate");
  std::vector<std::string> overrides;
  bool has_nn = false;
  auto stage_of = [](const ConfigValue& entry) {
    const ConfigValue* name = entry.get("stage");
    return name ? name->scalar : std::string();
  };
  bool own_model = true, has_fallback = false;
  for (const ConfigValue& entry : list->items) {
    const std::string name = stage_of(entry);
    has_fallback = has_fallback || name == "post.fallback";
    if (name.rfind("nn.", 0) != 0) continue;
    const ConfigValue* id = entry.get("id");
    overrides.push_back((id ? id->scalar : name) + ".model=" + fs::absolute(plan.model).string());
    has_nn = true;
    const ConfigValue* with = entry.get("with");
    const ConfigValue* model = with ? with->get("model") : nullptr;
    if (model && fs::weakly_canonical(plan.config.parent_path() / model->scalar) != fs::weakly_canonical(plan.model))
      own_model = false;
  }
  if (!has_nn) throw ConfigError(list->where, "", "", "the pipeline has no nn stage to evaluate the model with");
  // The fallback pipelines keep their own models: the tables would mix theirs in.
  if (has_fallback && !own_model)
    std::fprintf(stderr,
                 "eval: %s has post.fallback, whose pipelines predict again with their own models (where the fit "
                 "check fails, or for a second opinion): the tables mix their patterns with %s's (--config configs/neuraltailor_fast.yaml "
                 "measures %s alone)\n",
                 plan.config.string().c_str(), plan.model.string().c_str(), plan.model.string().c_str());
  if (plan.noise_sigma_cm > 0) {
    auto at = std::find_if(list->items.begin(), list->items.end(),
                           [&](const ConfigValue& e) { return stage_of(e) == "pcl.resample"; });
    if (at == list->items.end())
      throw ConfigError(list->where, "", "", "noise is added after pcl.resample, which this pipeline does not have");
    char text[160];
    std::snprintf(text, sizeof text, "{stage: noise.gaussian, with: {sigma: %.17g, seed: %d}}", plan.noise_sigma_cm,
                  plan.seed);
    list->items.insert(at + 1, parse_yaml(text, "eval --noise", fs::current_path().string()));
  }
  overrides.insert(overrides.end(), plan.overrides.begin(), plan.overrides.end());
  return Pipeline::from_config(root, overrides);
}

RunOptions eval_run_options(const EvalPlan& plan, const fs::path& output) {
  RunOptions o;
  o.output = output;
  o.threads = plan.threads;
  o.batch = plan.batch;
  o.overwrite = true;
  o.progress = RunOptions::Progress::Lines;
  return o;
}

std::string read_text_file(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Panels whose loop did not close, as io.write_pattern's summary.json lists them.
std::vector<std::string> open_loops_of(const fs::path& summary) {
  if (!fs::exists(summary)) return {};
  const nlohmann::json j = nlohmann::json::parse(read_text_file(summary), nullptr, false);
  if (!j.is_object() || !j.contains("open_loops")) return {};
  return j["open_loops"].get<std::vector<std::string>>();
}

// The fit check of a pipeline with post.refit, per set: how many predictions
// sew, and how far (symmetric Chamfer) the sewn garments lie from the inputs.
struct RefitStats {
  int sewn = 0, patterns = 0;
  std::vector<double> chamfer_cm;  // of the sewn ones
};

struct EvalResult {
  nn::Evaluation evaluation;
  std::map<std::string, std::pair<int, int>> draped;  // per set: (draped with every gate passed, patterns)
  std::map<std::string, RefitStats> refit;            // per set, when the pipeline has post.refit
};

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

EvalResult evaluate_through_pipeline(const EvalPlan& plan) {
  nn::ShapeModelInfo info;
  nn::ShapeModel::load(fs::exists(plan.model / "shape") ? plan.model / "shape" : plan.model, &info);
  const std::vector<EvalSample> samples = eval_samples(plan);
  const Pipeline pipeline = eval_pipeline(plan);
  const fs::path predictions = plan.output / "predictions";
  // Each packet's id (which seeds its random numbers, the resampling among them)
  // is the mesh's file name, as `run --input MESH` names it: eval of a sample is
  // `run` on its mesh, to the last digit.
  std::vector<Job> jobs;
  for (const auto& s : samples) jobs.push_back({s.mesh.filename().string(), s.mesh, predictions / s.id, {}, {}});
  std::fprintf(stderr, "eval: %s over %zu samples of %s\n", plan.config.c_str(), samples.size(), plan.dataset.c_str());
  const RunSummary run = run_jobs(pipeline, jobs, eval_run_options(plan, predictions));

  EvalResult out;
  std::map<std::string, MetricsAggregate> by_set;
  std::vector<std::string> set_order;
  for (const auto& s : samples) {
    if (!by_set.count(s.set)) set_order.push_back(s.set);
    const Pattern truth = [&] {
      Pattern t = read_specification(s.truth);
      assign_panel_classes(t, info.classes);
      return t;
    }();
    const fs::path spec = predictions / s.id / "specification.json";
    Pattern predicted;  // a failed input counts as a prediction without panels
    std::vector<std::string> open;
    if (fs::exists(spec)) {
      predicted = read_specification(spec);
      assign_panel_classes(predicted, info.classes);
      open = open_loops_of(predictions / s.id / "summary.json");
    }
    by_set[s.set].add(s.type, evaluate_pattern(truth, predicted, info.classes, open));
  }
  if (run.failed)
    std::fprintf(stderr, "eval: %d of %zu inputs failed (counted as empty predictions)\n", run.failed, samples.size());
  out.evaluation.model = fs::absolute(plan.model).string();
  out.evaluation.stitches = std::any_of(pipeline.stages().begin(), pipeline.stages().end(),
                                        [](const StageSlot& s) { return s.stage->name() == "nn.classify_stitches"; });
  // The fit check, where the pipeline re-drapes its patterns (post.refit):
  // results are in job order, one per sample.
  if (std::any_of(pipeline.stages().begin(), pipeline.stages().end(),
                  [](const StageSlot& s) { return s.stage->name() == "post.refit"; }))
    for (size_t i = 0; i < samples.size(); ++i) {
      RefitStats& r = out.refit[samples[i].set];
      ++r.patterns;  // a failed input or an unsewn pattern counts as not sewn
      const auto& m = run.results[i].metrics;
      const auto sewn = m.find("refit.sewn"), chamfer = m.find("refit.chamfer_cm");
      if (run.results[i].status != InputStatus::Ok || sewn == m.end() || sewn->second != 1) continue;
      ++r.sewn;
      if (chamfer != m.end()) r.chamfer_cm.push_back(chamfer->second);
    }
  for (const auto& name : set_order) {
    // Unseen types: stitches only where the panel count is right (the paper's rule).
    const bool only_right_count = name == "unseen";
    out.evaluation.sets.push_back(
        {name, by_set[name].overall(only_right_count), by_set[name].per_type(only_right_count)});
  }

  if (plan.drape) {
    const fs::path drape_config = plan.config.parent_path() / "drape_patterns.yaml";
    const Pipeline drape = Pipeline::load(drape_config);
    std::vector<Job> drape_jobs;
    for (const auto& s : samples)
      if (fs::exists(predictions / s.id / "specification.json"))
        drape_jobs.push_back({s.id + "/specification.json",
                              predictions / s.id / "specification.json",
                              plan.output / "draped" / s.id,
                              {},
                              {}});
    std::fprintf(stderr, "eval: draping %zu predicted patterns with %s\n", drape_jobs.size(), drape_config.c_str());
    const RunSummary draped = run_jobs(drape, drape_jobs, eval_run_options(plan, plan.output / "draped"));
    std::map<std::string, InputStatus> status;
    for (const auto& r : draped.results) status[r.input.string()] = r.status;
    for (const auto& s : samples) {
      auto& [ok, total] = out.draped[s.set];
      ++total;
      ok += status[(predictions / s.id / "specification.json").string()] == InputStatus::Ok;
    }
  }
  return out;
}

std::string refit_markdown(const EvalResult& r) {
  if (r.refit.empty()) return "";
  std::ostringstream s;
  s << "\n### Fit check: post.refit sews each prediction and measures it against the input\n\n"
    << "| set | sewn | patterns | share | Chamfer of the sewn, median (cm) | mean (cm) |\n|---|---|---|---|---|---|\n";
  for (const auto& [set, f] : r.refit) {
    const double mean = f.chamfer_cm.empty() ? 0
                                             : std::accumulate(f.chamfer_cm.begin(), f.chamfer_cm.end(), 0.0) /
                                                   double(f.chamfer_cm.size());
    char line[200];
    std::snprintf(line, sizeof line, "| %s | %d | %d | %.1f %% | %.2f | %.2f |\n", set.c_str(), f.sewn, f.patterns,
                  f.patterns ? 100.0 * f.sewn / f.patterns : 0.0, median_of(f.chamfer_cm), mean);
    s << line;
  }
  return s.str();
}

std::string drape_markdown(const EvalResult& r) {
  if (r.draped.empty()) return "";
  std::ostringstream s;
  s << "\n### Sewn again: predicted patterns that drape with configs/drape_patterns.yaml\n\n"
    << "| set | draped | patterns | share |\n|---|---|---|---|\n";
  for (const auto& [set, counts] : r.draped) {
    char line[160];
    std::snprintf(line, sizeof line, "| %s | %d | %d | %.1f %% |\n", set.c_str(), counts.first, counts.second,
                  counts.second ? 100.0 * counts.first / counts.second : 0.0);
    s << line;
  }
  return s.str();
}

struct SweepConfig {
  fs::path model, pipeline;
  std::string mesh;
  std::vector<double> sigmas;
  int seed = 0;

  void declare(Params& p) {
    p.add("model", &model, fs::path(), "Model folder (relative to this file)");
    p.add(
        "pipeline", &pipeline, fs::path("neuraltailor_fast.yaml"),
        "The pipeline to measure, as `run` runs it (relative to this file; default the networks alone, without "
        "the default pipeline's fit check of about 1 s per garment and level); noise.gaussian goes in after "
        "pcl.resample");
    p.add_choice("mesh", &mesh, "sim", {"sim", "scan_imitation"}, "Which mesh of each sample the clouds come from");
    p.add("noise_sigma_cm", &sigmas, {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0},
          "Gaussian noise levels (sigma, cm) to evaluate at");
    p.add("seed", &seed, 0, "Seed of the noise").min(0);
  }
};

// Panel L2 and #Panels against sigma, one line per set.
std::string sweep_svg(const std::vector<double>& sigmas, const std::vector<nn::Evaluation>& runs,
                      const std::string& title) {
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
  std::vector<Chart> charts(2);
  for (int k = 0; k < 2; ++k) {
    Chart& c = charts[size_t(k)];
    c.title = title + ": " + (k == 0 ? "Panel L2 (cm)" : "#Panels (%)");
    c.x_label = "noise sigma (cm)";
    c.x_ticks = sigmas;
    c.x_max = *std::max_element(sigmas.begin(), sigmas.end());
    if (k == 1) c.y_max = 100;
    for (size_t set = 0; set < runs.front().sets.size(); ++set) {
      ChartSeries series{runs.front().sets[set].name, colours[set % 3], {}};
      for (size_t i = 0; i < runs.size(); ++i) {
        const MetricsSummary& m = runs[i].sets[set].overall;
        series.points.push_back({sigmas[i], k == 0 ? m.panel_l2_cm : 100 * m.panel_count_accuracy});
      }
      c.series.push_back(series);
    }
  }
  return charts_svg(charts, 420, 320);
}

}  // namespace

void configure_inference_threads() { nn::configure_threads(1); }

int eval_command(const EvalArgs& a) {
  configure_inference_threads();
  EvalPlan plan;
  plan.config = a.config;
  plan.model = a.model_dir;
  plan.dataset = a.dataset;
  plan.mesh = a.input_kind;
  plan.noise_sigma_cm = a.noise_sigma_cm;
  plan.threads = a.threads;
  plan.batch = a.batch;
  plan.validation = a.validation;
  plan.drape = a.drape;
  plan.overrides = a.overrides;
  const bool keep = !a.output.empty();
  plan.output =
      keep ? fs::path(a.output) : fs::temp_directory_path() / ("neuraltailor_eval_" + std::to_string(::getpid()));
  const EvalResult r = evaluate_through_pipeline(plan);
  const std::string markdown = nn::evaluation_markdown(r.evaluation) + drape_markdown(r) + refit_markdown(r);
  std::fputs(markdown.c_str(), stdout);
  if (keep) {
    write_file_atomic(plan.output / "evaluation.md", markdown);
    nlohmann::json j = nlohmann::json::parse(nn::evaluation_json(r.evaluation));
    for (const auto& [set, counts] : r.draped)
      j["sets"][set]["draped"] = {{"ok", counts.first}, {"patterns", counts.second}};
    for (const auto& [set, f] : r.refit)
      j["sets"][set]["refit"] = {{"sewn", f.sewn},
                                 {"patterns", f.patterns},
                                 {"chamfer_cm", f.chamfer_cm},
                                 {"chamfer_median_cm", median_of(f.chamfer_cm)}};
    j["config"] = fs::absolute(plan.config).string();
    write_file_atomic(plan.output / "evaluation.json", j.dump(2) + "\n");
    std::fprintf(stderr, "written %s/evaluation.md, evaluation.json; the predictions are in %s/predictions\n",
                 plan.output.c_str(), plan.output.c_str());
  } else {
    fs::remove_all(plan.output);
  }
  return 0;
}

int sweep_command(const std::string& config, const std::string& dataset, const std::string& output, int threads) {
  const ConfigValue root = read_yaml(config);
  SweepConfig c;
  Params params;
  const ConfigValue* block = &assign_section(root, "sweep", "sweep options", c, params);
  if (c.model.empty()) throw ConfigError(block->where, "sweep:", "model", "the model folder is required");
  if (!fs::is_directory(c.model))
    throw ConfigError(block->get("model")->where, "sweep:", "model",
                      "model folder \"" + c.model.string() + "\" does not exist");
  if (!fs::exists(c.pipeline))
    throw ConfigError(block->get("pipeline") ? block->get("pipeline")->where : block->where, "sweep:", "pipeline",
                      "pipeline config \"" + c.pipeline.string() + "\" does not exist");
  if (c.sigmas.empty()) throw ConfigError(block->where, "sweep:", "noise_sigma_cm", "needs at least one noise level");
  for (double v : c.sigmas)
    if (!(v >= 0))
      throw ConfigError(block->get("noise_sigma_cm")->where, "sweep:", "noise_sigma_cm", "noise levels must be >= 0");
  configure_inference_threads();
  std::vector<nn::Evaluation> runs;
  std::ostringstream csv, md;
  csv << "sigma_cm,set,patterns,panel_l2_cm,panels_pct,edges_pct,rotation_l2,translation_l2_cm,stitch_precision_pct,"
         "stitch_recall_pct\n";
  md << "| sigma (cm) | set | patterns | Panel L2 (cm) | #Panels | #Edges | Rot L2 | Transl L2 (cm) | stitch P | "
        "stitch R |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  const auto start = std::chrono::steady_clock::now();
  const fs::path out(output);
  for (size_t i = 0; i < c.sigmas.size(); ++i) {
    EvalPlan plan;
    plan.config = c.pipeline;
    plan.model = c.model;
    plan.dataset = dataset;
    plan.mesh = c.mesh;
    plan.noise_sigma_cm = c.sigmas[i];
    plan.seed = c.seed;
    plan.threads = threads;
    char folder[64];
    std::snprintf(folder, sizeof folder, "sigma_%g", c.sigmas[i]);
    plan.output = out / folder;
    runs.push_back(evaluate_through_pipeline(plan).evaluation);
    for (const auto& set : runs.back().sets) {
      const MetricsSummary& s = set.overall;
      char line[512];
      std::snprintf(line, sizeof line, "%g,%s,%d,%.4f,%.2f,%.2f,%.4f,%.4f,%.2f,%.2f\n", c.sigmas[i], set.name.c_str(),
                    s.patterns, s.panel_l2_cm, 100 * s.panel_count_accuracy, 100 * s.edge_count_accuracy, s.rotation_l2,
                    s.translation_l2_cm, 100 * s.stitch_precision, 100 * s.stitch_recall);
      csv << line;
      std::snprintf(line, sizeof line,
                    "| %g | %s | %d | %.2f | %.1f %% | %.1f %% | %.3f | %.2f | %.1f %% | %.1f %% |\n", c.sigmas[i],
                    set.name.c_str(), s.patterns, s.panel_l2_cm, 100 * s.panel_count_accuracy,
                    100 * s.edge_count_accuracy, s.rotation_l2, s.translation_l2_cm, 100 * s.stitch_precision,
                    100 * s.stitch_recall);
      md << line;
    }
    std::fprintf(stderr, "sigma %g cm done (%zu/%zu, %.0f s)\n", c.sigmas[i], i + 1, c.sigmas.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  fs::create_directories(out);
  write_file_atomic(out / "sweep.csv", csv.str());
  write_file_atomic(out / "sweep.md", md.str());
  write_file_atomic(out / "sweep.svg", sweep_svg(c.sigmas, runs, c.mesh == "sim" ? "noise" : "scan imitation + noise"));
  std::fputs(md.str().c_str(), stdout);
  std::fprintf(stderr, "written %s/sweep.csv, sweep.md, sweep.svg\n", output.c_str());
  return 0;
}

int compare_command(const std::string& predicted, const std::string& truth) {
  const PanelClasses classes = PanelClasses::defaults();
  Pattern p = read_specification(predicted), t = read_specification(truth);
  assign_panel_classes(p, classes);
  assign_panel_classes(t, classes);
  const fs::path summary = fs::path(predicted).parent_path() / "summary.json";
  const PatternMetrics m = evaluate_pattern(t, p, classes, open_loops_of(summary));
  nlohmann::ordered_json j = {{"true_panels", m.true_panels},
                              {"predicted_panels", m.predicted_panels},
                              {"panel_count_correct", m.panel_count_correct},
                              {"edge_count_accuracy", m.edge_count_accuracy},
                              {"panel_l2_cm", m.panel_l2_cm()},
                              {"rotation_l2", m.rotation_l2()},
                              {"translation_l2_cm", m.translation_l2_cm()}};
  if (m.stitch_precision) j["stitch_precision"] = *m.stitch_precision;
  if (m.stitch_recall) j["stitch_recall"] = *m.stitch_recall;
  std::printf("%s\n", j.dump(2).c_str());
  return 0;
}

int seams_command(const std::string& model_dir, const std::string& dataset) {
  const fs::path folder = fs::path(model_dir) / "stitch";
  nn::LoadedStitchMlp stitch = nn::load_stitch_mlp(folder);
  const fs::path split_file = fs::path(dataset) / "split.json";
  const DatasetSplit split = read_split(split_file);
  const std::set<std::string> unseen(split.unseen.begin(), split.unseen.end());
  const PanelClasses classes = PanelClasses::defaults();
  std::vector<Pattern> patterns;
  for (const DatasetSample& s : list_dataset(dataset)) {
    if (unseen.count(s.id)) continue;
    Pattern p = read_specification(s.specification());
    assign_panel_classes(p, classes);
    patterns.push_back(std::move(p));
  }
  if (patterns.empty()) throw std::runtime_error(dataset + ": no seen-type garments (every sample is in \"unseen\")");
  stitch.info.seams = nn::seam_kinds(patterns);
  stitch.info.garment_seams = nn::garment_seam_kinds(patterns);
  nn::save_model(folder, stitch.model, stitch.info);
  std::fprintf(stderr, "%zu kinds of seam of %zu sets of panel classes from %zu garments of %s written to %s\n",
               stitch.info.seams.size(), stitch.info.garment_seams.size(), patterns.size(), dataset.c_str(),
               (folder / "model.json").c_str());
  return 0;
}

int segment_command(const std::string& model_dir, const std::string& dataset, int threads, double parts,
                    double outfits) {
  nn::configure_threads(threads);
  const fs::path folder(model_dir);
  nn::ShapeModelInfo info;
  nn::ShapeModel shape = nn::ShapeModel::load(folder / "shape", &info);
  shape.module().eval();
  nn::DataOptions data;
  data.root = dataset;
  data.points = nn::training_points(info);
  data.classes = info.classes;
  data.point_slots = true;
  const DatasetSplit split = nn::read_dataset_split(dataset);
  if (split.train.empty() || split.validation.empty())
    throw std::runtime_error(dataset + "/split.json: the point segmenter needs training and validation garments (" +
                             std::to_string(split.train.size()) + " and " + std::to_string(split.validation.size()) +
                             ")");
  std::vector<nn::TrainingSample> training = nn::load_samples(data, split.train);
  const std::vector<nn::TrainingSample> validation = nn::load_samples(data, split.validation);
  const size_t garments = training.size();
  // Parts and outfits made as the shape models' training makes them (fixed
  // seeds), so that the segmenter also sees components apart and together,
  // as unseen garment types have them (models/neuraltailor/CARD.md).
  std::vector<nn::TrainingSample> extra;
  if (parts > 0)
    extra = nn::part_samples(training, int(std::lround(parts * double(garments))), nn::fit_presence_groups(training),
                             data, 11);
  if (outfits > 0) {
    std::vector<nn::TrainingSample> o =
        nn::outfit_samples(training, int(std::lround(outfits * double(garments))), data, 7);
    extra.insert(extra.end(), std::make_move_iterator(o.begin()), std::make_move_iterator(o.end()));
  }
  training.insert(training.end(), std::make_move_iterator(extra.begin()), std::make_move_iterator(extra.end()));
  std::fprintf(stderr,
               "training the point segmenter of %s on %zu garments and %zu parts and outfits (%zu garments for "
               "validation), %d points each\n",
               model_dir.c_str(), garments, training.size() - garments, validation.size(), data.points);
  const nn::TrainedSegmenter trained =
      nn::train_point_segmenter(shape, info, training, validation, data.points, nn::SegmenterTraining{},
                                [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  nn::PointSegmenter model = trained.model;
  nlohmann::ordered_json recipe = nlohmann::ordered_json::parse(trained.info.training_json);
  recipe["data"] = dataset;
  recipe["parts"] = parts;
  recipe["outfits"] = outfits;
  for (const auto& [name, ids] : {std::pair{"test", split.test}, std::pair{"unseen", split.unseen}}) {
    if (ids.empty()) continue;
    const double accuracy =
        nn::segmentation_accuracy(shape, info, model, nn::load_samples(data, ids), data.points);
    std::fprintf(stderr, "accuracy on the %s garments: %.2f %%\n", name, 100 * accuracy);
    recipe[std::string(name) + "_accuracy"] = accuracy;
  }
  nn::PointSegmenterInfo written = trained.info;
  written.training_json = recipe.dump();
  nn::save_model(folder / "segmentation", model, written);
  std::fprintf(stderr, "point segmenter (validation accuracy %.2f %%, offsets of %zu panel classes) written to %s\n",
               100 * trained.validation_accuracy, trained.info.offsets.size(),
               (folder / "segmentation").c_str());
  return 0;
}

}  // namespace nt
