// SPDX-License-Identifier: BSD-3-Clause
// `neuraltailor synth CONFIG --output DIR`: every garment type of the config's
// `dataset:` block sampled, draped and written as a dataset, one job per sample,
// resumable (finished samples are kept), with dataset_properties.json per type
// and split.json for the whole set.

#include "apps/synth_command.hpp"

#include "garment/atomic_file.hpp"
#include "garment/dataset.hpp"
#include "pipeline/config.hpp"
#include "pipeline/errors.hpp"
#include "pipeline/params.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/section.hpp"
#include "pipeline/runner.hpp"
#include "synth/dataset_plan.hpp"
#include "synth/garment_type.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

namespace fs = std::filesystem;

namespace nt {
namespace {

using synth::DatasetPlan;

// The `dataset:` section of a synth config, read as every other section is.
struct PlanSection {
  int seed = 1, unseen = 150;
  fs::path types;
  void declare(Params& p) {
    p.add("seed", &seed, 1, "Seed of the whole dataset (each sample's design seed derives from it)").min(0);
    p.add("types", &types, fs::path(), "Folder of garment type files (<type>.yaml)").must_exist();
    p.add("unseen_count", &unseen, 150, "Samples of each unseen type").min(0);
  }
};

struct SplitSection {
  int train = 400, validation = 100, test = 100;
  void declare(Params& p) {
    p.add("train", &train, 400, "Training samples of each seen type").min(0);
    p.add("validation", &validation, 100, "Validation samples of each seen type").min(0);
    p.add("test", &test, 100, "Test samples of each seen type").min(0);
  }
};

DatasetPlan read_plan(const ConfigValue& root) {
  PlanSection p;
  Params params;
  const std::string what = "dataset options (seed, types, seen_split, unseen_count)";
  const ConfigValue* d = root.kind == ConfigValue::Kind::Map ? root.get("dataset") : nullptr;
  if (!d || d->kind != ConfigValue::Kind::Map) throw ConfigError(root.where, "", "", "no 'dataset:' map of " + what);
  // seen_split is a map of its own, read as the section dataset.seen_split.
  ConfigValue own = *d;
  own.fields.erase(std::remove_if(own.fields.begin(), own.fields.end(),
                                  [](const ConfigValue::Field& f) { return f.key == "seen_split"; }),
                   own.fields.end());
  assign_map(own, "dataset", p, params);
  if (p.types.empty()) throw ConfigError(d->where, "dataset:", "types", "the folder of garment type files is required");
  SplitSection split;
  Params split_params;
  if (const ConfigValue* s = d->get("seen_split")) assign_map(*s, "dataset.seen_split", split, split_params);
  DatasetPlan plan;
  plan.seed = std::uint64_t(p.seed);
  plan.types_dir = p.types;
  plan.unseen = p.unseen;
  plan.train = split.train, plan.validation = split.validation, plan.test = split.test;
  return plan;
}

}  // namespace

int synth_command(const SynthArgs& a) {
  install_stop_handlers();  // before the body and types load, as for run
  const ConfigValue root = read_yaml(a.config);
  const DatasetPlan plan = read_plan(root);
  const Pipeline pipeline = Pipeline::from_config(root, a.overrides, Data::Design, {"dataset"});
  const std::vector<synth::GarmentType> types = synth::load_garment_types(plan.types_dir);

  const std::vector<synth::TypePlan> plans = synth::plan_types(plan, types, a.per_type);
  std::vector<Job> jobs;
  for (const auto& p : plans)
    for (int i = 0; i < p.count; ++i) {
      Job job;
      job.id = p.sample_id(i);
      job.output = fs::path(a.output) / job.id;
      job.design = Design{p.type, synth::sample_seed(plan.seed, p.type, i)};
      job.metadata = {{"type", p.type}, {"seed", std::to_string(job.design->seed)}, {"index", std::to_string(i)}};
      jobs.push_back(job);
    }

  RunOptions o;
  o.output = a.output;
  o.threads = a.threads;
  o.overwrite = a.overwrite;
  if (a.quiet) o.progress = RunOptions::Progress::Quiet;
  o.shard_index = a.shard_index;
  o.shard_count = a.shard_count;
  const RunSummary summary = run_jobs(pipeline, shard(jobs, o.shard_index, o.shard_count), o);

  // What each type folder holds now (this run's samples and those of earlier runs).
  std::map<std::string, const InputResult*> result_of;
  for (const auto& r : summary.results) result_of[r.input.string()] = &r;
  DatasetSplit split;
  for (const auto& p : plans) {
    nlohmann::ordered_json props;
    props["name"] = p.folder;
    props["garment_type"] = p.type;
    props["split"] = p.split;
    props["size"] = p.count;
    props["seed"] = plan.seed;
    props["config"] = fs::absolute(a.config).string();
    std::vector<std::string> failed;
    nlohmann::ordered_json reasons = nlohmann::ordered_json::object();
    std::vector<double> drape_seconds;
    int present = 0;
    for (int i = 0; i < p.count; ++i) {
      const std::string name = p.sample_name(i), id = p.sample_id(i);
      const auto r = result_of.find(id);
      if (r != result_of.end() && r->second->status == InputStatus::Failed) {
        failed.push_back(name);
        reasons[name] = r->second->error;
      }
      if (r != result_of.end() && r->second->metadata.count("drape_seconds"))
        drape_seconds.push_back(std::stod(r->second->metadata.at("drape_seconds")));
      if (!fs::exists(fs::path(a.output) / id / "specification.json")) continue;
      ++present;
      const std::string part = p.split_of(i);
      auto& list = part == "unseen"       ? split.unseen
                   : part == "train"      ? split.train
                   : part == "validation" ? split.validation
                                          : split.test;
      list.push_back(id);
    }
    props["generated"] = present;
    props["failed"] = failed;
    props["failure_reasons"] = reasons;
    if (!drape_seconds.empty()) {
      std::sort(drape_seconds.begin(), drape_seconds.end());
      props["drape_seconds_median"] = drape_seconds[drape_seconds.size() / 2];
    }
    fs::create_directories(fs::path(a.output) / p.folder);
    write_file_atomic(fs::path(a.output) / p.folder / "dataset_properties.json", props.dump(2) + "\n");
  }
  write_split(split, fs::path(a.output) / "split.json");
  std::fprintf(stderr, "%d ok, %d skipped, %d failed; %zu train, %zu validation, %zu test, %zu unseen in %s\n",
               summary.ok, summary.skipped, summary.failed, split.train.size(), split.validation.size(),
               split.test.size(), split.unseen.size(), a.output.c_str());
  if (summary.not_run) {
    std::fprintf(stderr, "stopped before %d samples; the same command goes on where this run stopped\n",
                 summary.not_run);
    return 130;
  }
  return 0;
}

}  // namespace nt
