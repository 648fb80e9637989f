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
#include "pipeline/pipeline.hpp"
#include "pipeline/runner.hpp"
#include "synth/garment_type.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

namespace fs = std::filesystem;

namespace nt {
namespace {

struct DatasetPlan {
  std::uint64_t seed = 1;
  fs::path types_dir;
  int train = 400, validation = 100, test = 100, unseen = 150;
};

int integer(const ConfigValue& v, const std::string& what, int min) {
  try {
    const long x = std::stol(v.scalar);
    if (v.kind == ConfigValue::Kind::Scalar && x >= min && std::to_string(x) == v.scalar) return int(x);
  } catch (const std::exception&) {
  }
  throw ConfigError(v.where, "", "", "dataset." + what + ": expected a whole number >= " + std::to_string(min));
}

DatasetPlan read_plan(const fs::path& config) {
  const ConfigValue root = read_yaml(config);
  const ConfigValue* d = root.get("dataset");
  if (!d || d->kind != ConfigValue::Kind::Map)
    throw ConfigError(root.where, "", "", "no 'dataset:' map (seed, types, seen_split, unseen_count)");
  DatasetPlan plan;
  for (const auto& f : d->fields) {
    if (f.key == "seed")
      plan.seed = std::uint64_t(integer(f.value, "seed", 0));
    else if (f.key == "types")
      plan.types_dir = fs::path(d->base_dir) / f.value.scalar;
    else if (f.key == "unseen_count")
      plan.unseen = integer(f.value, "unseen_count", 0);
    else if (f.key == "seen_split") {
      for (const auto& s : f.value.fields) {
        if (s.key == "train")
          plan.train = integer(s.value, "seen_split.train", 0);
        else if (s.key == "validation")
          plan.validation = integer(s.value, "seen_split.validation", 0);
        else if (s.key == "test")
          plan.test = integer(s.value, "seen_split.test", 0);
        else
          throw ConfigError(s.key_where, "", "",
                            "unknown key \"" + s.key + "\" in dataset.seen_split (train, validation, test)");
      }
    } else {
      throw ConfigError(f.key_where, "", "",
                        "unknown key \"" + f.key + "\" in dataset (seed, types, seen_split, unseen_count)");
    }
  }
  if (plan.types_dir.empty())
    throw ConfigError(d->where, "", "", "dataset.types: the folder of garment type files is missing");
  return plan;
}

std::uint64_t sample_seed(std::uint64_t dataset_seed, const std::string& type, int index) {
  std::uint64_t h = 1469598103934665603ull ^ dataset_seed;
  for (unsigned char c : type) h = (h ^ c) * 1099511628211ull;
  return (h ^ std::uint64_t(index)) * 0x9E3779B97F4A7C15ull >> 1;  // keep it positive when printed as signed
}

}  // namespace

int synth_command(const SynthArgs& a) {
  const DatasetPlan plan = read_plan(a.config);
  const Pipeline pipeline = Pipeline::from_config(read_yaml(a.config), a.overrides, Data::Design, {"dataset"});
  const std::vector<synth::GarmentType> types = synth::load_garment_types(plan.types_dir);

  struct TypePlan {
    std::string name, split, folder;
    int train = 0, validation = 0, test = 0, count = 0;
  };
  std::vector<TypePlan> plans;
  std::vector<Job> jobs;
  for (const auto& t : types) {
    TypePlan p{t.name, t.split, "", 0, 0, 0, 0};
    if (t.split == "seen") {
      if (a.per_type >= 0) {  // keep the configured proportions
        const double total = std::max(1, plan.train + plan.validation + plan.test);
        p.validation = int(a.per_type * plan.validation / total);
        p.test = int(a.per_type * plan.test / total);
        p.train = a.per_type - p.validation - p.test;
      } else {
        p.train = plan.train, p.validation = plan.validation, p.test = plan.test;
      }
      p.count = p.train + p.validation + p.test;
    } else {
      p.count = a.per_type >= 0 ? a.per_type : plan.unseen;
    }
    p.folder = t.name + "_" + std::to_string(p.count);
    for (int i = 0; i < p.count; ++i) {
      char name[256];
      std::snprintf(name, sizeof name, "%s_%05d", t.name.c_str(), i);
      Job job;
      job.id = p.folder + "/" + name;
      job.output = fs::path(a.output) / job.id;
      job.design = Design{t.name, sample_seed(plan.seed, t.name, i)};
      job.metadata = {{"type", t.name}, {"seed", std::to_string(job.design->seed)}, {"index", std::to_string(i)}};
      jobs.push_back(job);
    }
    plans.push_back(p);
  }

  RunOptions o;
  o.output = a.output;
  o.threads = a.threads;
  o.overwrite = a.overwrite;
  if (a.quiet) o.progress = RunOptions::Progress::Quiet;
  o.shard_index = a.shard_index;
  o.shard_count = a.shard_count;
  install_stop_handlers();
  const RunSummary summary = run_jobs(pipeline, shard(jobs, o.shard_index, o.shard_count), o);

  // What each type folder holds now (this run's samples and those of earlier runs).
  std::map<std::string, const InputResult*> result_of;
  for (const auto& r : summary.results) result_of[r.input.string()] = &r;
  DatasetSplit split;
  for (const auto& p : plans) {
    nlohmann::ordered_json props;
    props["name"] = p.folder;
    props["garment_type"] = p.name;
    props["split"] = p.split;
    props["size"] = p.count;
    props["seed"] = plan.seed;
    props["config"] = fs::absolute(a.config).string();
    std::vector<std::string> failed;
    nlohmann::ordered_json reasons = nlohmann::ordered_json::object();
    std::vector<double> drape_seconds;
    int present = 0;
    for (int i = 0; i < p.count; ++i) {
      char name[256];
      std::snprintf(name, sizeof name, "%s_%05d", p.name.c_str(), i);
      const std::string id = p.folder + "/" + name;
      const auto r = result_of.find(id);
      if (r != result_of.end() && r->second->status == InputStatus::Failed) {
        failed.push_back(name);
        reasons[name] = r->second->error;
      }
      if (r != result_of.end() && r->second->metadata.count("drape_seconds"))
        drape_seconds.push_back(std::stod(r->second->metadata.at("drape_seconds")));
      if (!fs::exists(fs::path(a.output) / id / "specification.json")) continue;
      ++present;
      auto& list = p.split == "unseen"          ? split.unseen
                   : i < p.train                ? split.train
                   : i < p.train + p.validation ? split.validation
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
