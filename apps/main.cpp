// SPDX-License-Identifier: BSD-3-Clause
// The neuraltailor command: run a pipeline over scans, check a configuration,
// list the stages.

#include "garment/text.hpp"
#include "pipeline/config.hpp"
#include "pipeline/errors.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/registry.hpp"
#include "pipeline/runner.hpp"
#include "pipeline/version.hpp"
#include "stages/builtin.hpp"
#ifdef NT_WITH_SYNTH
#include "apps/render_command.hpp"
#include "apps/synth_command.hpp"
#endif
#ifdef NT_WITH_NN
#include "apps/learn_commands.hpp"
#endif

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kUsage = R"(neuraltailor )" NT_VERSION R"( - sewing patterns from 3D garment scans

usage:
  neuraltailor run CONFIG --input DIR|FILE --output DIR [options]
      Run the pipeline of CONFIG on every scan under DIR (recursively, sorted),
      one output folder per input.
        --threads N     inputs processed at once (default 1)
        --batch N       inputs each thread takes through the stages together
                        (the nn stages run them as one batch; default 1)
        --shard I/N     only the I-th of N slices of the input list (0 <= I < N);
                        taken from SLURM_ARRAY_TASK_ID/COUNT when those are set
        --overwrite     redo inputs whose output folder already exists
        --set S.O=V     override option O of stage S (repeatable)
        --quiet         no progress output
  neuraltailor merge-reports OUTPUT
      After a run or synth in shards (--shard, a Slurm job array): the shards'
      reports (run_report.shard-I-of-N.json) as one run_report.json; an error
      naming the shards with no report yet. Exit 1 when inputs failed.
  neuraltailor validate CONFIG [--set S.O=V ...]
      Check a configuration (stages, options, the chain) without running it.
  neuraltailor stages [--verbose]
      List the registered stages; --verbose adds every option with its type,
      default and help.
  neuraltailor synth CONFIG --output DIR [--per-type N] [--threads N] [--shard I/N]
                     [--overwrite] [--quiet] [--set S.O=V ...]
      Generate synthetic garments as a dataset (configs/synth/dataset.yaml):
      every garment type of the config's `dataset:` block, sampled, draped on
      the body and written in the dataset layout, with split.json. Resumable:
      finished samples are kept. --per-type N makes N samples of every type;
      --shard I/N (or Slurm's array variables) as for run.
  neuraltailor train CONFIG --output MODEL_DIR [--nproc N] [--set train.OPTION=V ...]
      Train the shape model on a dataset (configs/train/*.yaml), then the
      stitch model on its predictions. Checkpoints every epoch: running the
      same command again resumes. --nproc N trains data-parallel in N
      processes on this machine (c10d, Gloo); across machines, start one
      process per rank with MASTER_ADDR, MASTER_PORT, RANK and WORLD_SIZE set.
  neuraltailor eval MODEL_DIR --input DATASET [--output DIR] [--config CONFIG]
                    [--mesh sim|scan_imitation] [--noise SIGMA_CM] [--validation]
                    [--drape] [--threads N] [--batch N] [--set S.O=V ...]
      The paper's Table 1 and Table 2 on the dataset's test samples (seen
      types) and unseen types, overall and per type, as Markdown (and JSON
      in DIR). The pipeline of CONFIG (default configs/neuraltailor.yaml), its
      nn stages pointed at MODEL_DIR, runs over the samples as `run` would,
      and the metrics come from the specification.json files it writes (kept
      in DIR/predictions). --noise inserts noise.gaussian after pcl.resample;
      --validation measures the validation split instead (to tune on);
      --drape drapes every prediction with configs/drape_patterns.yaml beside
      CONFIG and reports the share that sews and drapes again.
  neuraltailor compare PREDICTED TRUTH
      The metrics of one specification.json against the true one, as JSON.
  neuraltailor seams MODEL_DIR --input DATASET
      Record in MODEL_DIR/stitch/model.json the kinds of seam (panel class,
      edge, edge count on both sides) of DATASET's seen-type garments: two
      panels of shapes those garments sew together are then stitched only as
      there. `train` records them from its own training garments.
  neuraltailor segment MODEL_DIR --input DATASET [--threads N] [--parts F] [--outfits F]
      Train MODEL_DIR's point segmenter (MODEL_DIR/segmentation): which
      panel class each point lies on, from the shape model's point features
      (kept as they are), on DATASET's training garments, with F times as
      many parts (a garment with a component taken away; default 0.3) and
      outfits (two garments worn together; default 0.15) made from them, the
      epoch with the best validation accuracy kept; and, fitted on the
      validation garments, where each class's panels sit from its points,
      for nn.place_by_points.
  neuraltailor sweep CONFIG --input DATASET --output DIR
      Table 1 and 2 at each noise level of the config's `sweep:` block
      (configs/robustness_sweep.yaml), through its pipeline: sweep.csv,
      sweep.md and sweep.svg.
  neuraltailor render SAMPLE... --output DIR [--size PIXELS]
      Front and back pictures (PNG) of dataset samples or OBJ garments over
      the body, coloured by panel, and a contact sheet of them all.
  neuraltailor --help | --version

Plugins: folders or .so files under `plugins:` in the config, and the
':'-separated NEURALTAILOR_PLUGIN_PATH.
Exit status: 0 success, 1 some inputs failed, 2 usage or configuration error.
)";

// The part of the usage text about one command: its lines from
// "  neuraltailor COMMAND" to the next command; empty for an unknown one.
std::string command_usage(const std::string& command) {
  const std::string text = kUsage, start = "\n  neuraltailor " + command;
  size_t from = text.find(start + " ");
  if (from == std::string::npos) from = text.find(start + "\n");
  if (from == std::string::npos) return "";
  size_t to = text.find("\n  neuraltailor ", from + 1);
  if (to == std::string::npos) to = text.find("\n\n", from + 1);
  return "usage:" + text.substr(from, to - from) + "\n";
}

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the commands read from their arguments; each command declares the
// part it takes (CLI11 subcommands), so a flag another command takes is an
// error naming this one.
struct Args {
  std::vector<std::string> positional;  // CONFIG or MODEL_DIR; compare: PREDICTED and TRUTH
  std::vector<std::string> samples;     // render
  std::vector<std::string> overrides;
  std::string input, output, shard, mesh = "sim", config = "configs/neuraltailor.yaml";
  int threads = 1, per_type = -1, size = 320, batch = 1, nproc = 1;
  double noise = 0, parts = 0.3, outfits = 0.15;
  bool overwrite = false, verbose = false, quiet = false, validation = false, drape = false;
};

// The commands this build has, with their options. Help is the usage text
// above (--help is answered before parsing), so CLI11's own is off.
struct Commands {
  CLI::App app{"neuraltailor"};
  Args a;

  // The first argument the command did not take, said as a user would want it.
  std::string unexpected(const std::string& name) {
    CLI::App* c = app.get_subcommand(name);
    const std::vector<std::string> rest = c->remaining();
    if (rest.empty()) return "";
    if (rest[0].size() < 2 || rest[0][0] != '-') return "unexpected argument \"" + rest[0] + "\"";
    std::vector<std::string> flags;
    for (const CLI::Option* o : c->get_options())
      if (!o->get_positional()) flags.push_back(o->get_name());
    return "unknown option " + rest[0] + " (" + name + " takes " + (flags.empty() ? "none" : nt::join(flags)) + ")";
  }
  bool has(const std::string& name) {
    return !app.get_subcommands([&](const CLI::App* c) { return c->get_name() == name; }).empty();
  }
  CLI::App* add(const std::string& name) {
    CLI::App* c = app.add_subcommand(name);
    c->set_help_flag();
    c->allow_extras();  // reported by unexpected(), naming the command's options
    return c;
  }
  static void one(CLI::App* c, const std::string& name, std::string& into) { c->add_option(name, into)->required(); }
  void overrides(CLI::App* c) {
    c->add_option("--set", a.overrides)->allow_extra_args(false);  // one value each time
  }
  void threads(CLI::App* c) { c->add_option("--threads", a.threads)->check(CLI::Range(1, 256)); }
  void batch(CLI::App* c) { c->add_option("--batch", a.batch)->check(CLI::Range(1, 4096)); }
  void output(CLI::App* c, bool required) {
    CLI::Option* o = c->add_option("--output", a.output);
    if (required) o->required();
  }
  void input(CLI::App* c) { c->add_option("--input", a.input)->required(); }

  Commands() {
    app.set_help_flag();
    app.require_subcommand(1, 1);
    a.positional.resize(2);
    CLI::App* c = add("run");
    one(c, "CONFIG", a.positional[0]);
    input(c), output(c, true), threads(c), batch(c), overrides(c);
    c->add_option("--shard", a.shard);
    c->add_flag("--overwrite", a.overwrite);
    c->add_flag("-q,--quiet", a.quiet);
    c = add("merge-reports");
    one(c, "OUTPUT", a.positional[0]);
    c = add("validate");
    one(c, "CONFIG", a.positional[0]);
    overrides(c);
    c = add("stages");
    c->add_flag("-v,--verbose", a.verbose);
#ifdef NT_WITH_NN
    c = add("train");
    one(c, "CONFIG", a.positional[0]);
    output(c, true), overrides(c);
    c->add_option("--nproc", a.nproc)->check(CLI::Range(1, 64));
    c = add("eval");
    one(c, "MODEL_DIR", a.positional[0]);
    input(c), output(c, false), threads(c), batch(c), overrides(c);
    c->add_option("--config", a.config);
    c->add_option("--mesh", a.mesh)->check(CLI::IsMember({"sim", "scan_imitation"}));
    c->add_option("--noise", a.noise)->check(CLI::Range(0.0, 100.0));
    c->add_flag("--validation", a.validation);
    c->add_flag("--drape", a.drape);
    c = add("compare");
    one(c, "PREDICTED", a.positional[0]);
    one(c, "TRUTH", a.positional[1]);
    c = add("seams");
    one(c, "MODEL_DIR", a.positional[0]);
    input(c);
    c = add("segment");
    one(c, "MODEL_DIR", a.positional[0]);
    input(c), threads(c);
    c->add_option("--parts", a.parts)->check(CLI::Range(0.0, 10.0));
    c->add_option("--outfits", a.outfits)->check(CLI::Range(0.0, 10.0));
    c = add("sweep");
    one(c, "CONFIG", a.positional[0]);
    input(c), output(c, true), threads(c);
#endif
#ifdef NT_WITH_SYNTH
    c = add("synth");
    one(c, "CONFIG", a.positional[0]);
    output(c, true), threads(c), overrides(c);
    c->add_option("--per-type", a.per_type)->check(CLI::Range(0, 1000000));
    c->add_option("--shard", a.shard);
    c->add_flag("--overwrite", a.overwrite);
    c->add_flag("-q,--quiet", a.quiet);
    c = add("render");
    c->add_option("SAMPLE", a.samples)->required();
    output(c, true);
    c->add_option("--size", a.size)->check(CLI::Range(32, 4096));
#endif
  }
};

int list_stages(bool verbose) {
  for (const nt::StageInfo* info : nt::Registry::instance().all()) {
    std::printf("%-24s %s%s\n", info->name.c_str(), info->description.c_str(),
                info->origin == "built-in" ? "" : ("  [" + info->origin + "]").c_str());
    if (!verbose) continue;
    nt::Params params;
    nt::Registry::instance().create(info->name, params);
    for (const auto& o : params.options()) {
      std::string bounds = o.bounds_text();
      std::printf("    %-16s %-15s default %s%s\n        %s\n", o.name().c_str(), o.type_name().c_str(),
                  o.default_text().c_str(), bounds.empty() ? "" : ("  " + bounds).c_str(), o.help().c_str());
    }
    if (params.options().empty()) std::printf("    (no options)\n");
  }
  return 0;
}

nt::Shard choose_shard_or_usage(const std::string& text) {
  try {
    return nt::choose_shard(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

int run(const Args& a) {
  // Before the config and models load: a stop asked for then is a run that
  // starts no input and says so, not a process ended without a report.
  nt::install_stop_handlers();
  nt::Pipeline pipeline = nt::Pipeline::load(a.positional[0], a.overrides);
#ifdef NT_WITH_NN
  nt::configure_inference_threads();
#endif
  nt::RunOptions o;
  o.input = a.input;
  o.output = a.output;
  o.threads = a.threads;
  o.batch = a.batch;
  o.overwrite = a.overwrite;
  if (a.quiet) o.progress = nt::RunOptions::Progress::Quiet;
  const nt::Shard shard = choose_shard_or_usage(a.shard);
  o.shard_index = shard.index;
  o.shard_count = shard.count;
  nt::RunSummary s = nt::run_folder(pipeline, o);
  std::fprintf(stderr, "%d ok, %d skipped, %d failed; report: %s\n", s.ok, s.skipped, s.failed, s.report.c_str());
  if (s.not_run) {
    std::fprintf(stderr, "stopped before %d inputs; the same command goes on where this run stopped\n", s.not_run);
    return 130;
  }
  return s.failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  // OpenMP reads its wait policy when it loads, before main: the `neuraltailor`
  // launcher (launcher.cpp) sets the passive one. Started directly, without a
  // policy, the program starts itself again with it.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    ::setenv("OMP_WAIT_POLICY", "passive", 1);
    ::execv("/proc/self/exe", argv);  // returns only on failure: carry on as we are
  }
  nt::link_builtin_stages();
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      const std::string usage = command_usage(command);
      if (usage.empty()) {
        std::fprintf(stderr, "neuraltailor: unknown command \"%s\"\n(neuraltailor --help for usage)\n",
                     command.c_str());
        return 2;
      }
      std::fputs(usage.c_str(), stdout);
      return 0;
    }
  if (command == "--version") {
    std::printf("neuraltailor %s (plugin ABI %d)\n", NT_VERSION, NT_ABI_VERSION);
    return 0;
  }
  Commands commands;
  const Args& a = commands.a;
  try {
    if (!commands.has(command)) throw UsageError("unknown command \"" + command + "\"");
    try {
      commands.app.parse(argc, argv);
      const std::string extra = commands.unexpected(command);
      if (!extra.empty()) throw UsageError(extra);
    } catch (const CLI::ParseError& e) {
      std::fprintf(stderr, "neuraltailor %s: %s\n(neuraltailor %s --help for its options)\n", command.c_str(), e.what(),
                   command.c_str());
      return 2;
    }
    nt::Registry::instance().load_plugins_from_environment();
    if (command == "stages") return list_stages(a.verbose);
    if (command == "validate") {
      // A `synth` plan (a dataset: section) is checked as `synth` runs it: its
      // packets start with a garment type and seed to sample.
      const nt::ConfigValue root = nt::read_yaml(a.positional[0]);
      bool plan = false;
      if (root.kind == nt::ConfigValue::Kind::Map)
        for (const auto& f : root.fields) plan = plan || f.key == "dataset";
      nt::Pipeline p = plan ? nt::Pipeline::from_config(root, a.overrides, nt::Data::Design, {"dataset"})
                            : nt::Pipeline::from_config(root, a.overrides);
      std::printf("%s: valid, %zu stages:", a.positional[0].c_str(), p.stages().size());
      for (const auto& s : p.stages()) std::printf(" %s", s.stage->name().c_str());
      std::printf("\n");
      return 0;
    }
    if (command == "run") return run(a);
    if (command == "merge-reports") {
      const nt::MergedReport m = nt::merge_shard_reports(a.positional[0]);
      std::printf("%d shards: %d ok, %d skipped, %d failed%s; report: %s\n", m.shards, m.ok, m.skipped, m.failed,
                  m.not_run ? (", " + std::to_string(m.not_run) + " not run").c_str() : "", m.file.c_str());
      return m.failed || m.not_run ? 1 : 0;
    }
#ifdef NT_WITH_NN
    if (command == "train")
      return nt::train_command(a.positional[0], a.output, a.overrides, a.nproc,
                               std::vector<std::string>(argv, argv + argc));
    if (command == "eval") {
      nt::EvalArgs e;
      e.model_dir = a.positional[0];
      e.dataset = a.input;
      e.output = a.output;
      e.config = a.config;
      e.input_kind = a.mesh;
      e.threads = a.threads;
      e.batch = a.batch;
      e.noise_sigma_cm = a.noise;
      e.validation = a.validation;
      e.drape = a.drape;
      e.overrides = a.overrides;
      return nt::eval_command(e);
    }
    if (command == "compare") return nt::compare_command(a.positional[0], a.positional[1]);
    if (command == "seams") return nt::seams_command(a.positional[0], a.input);
    if (command == "segment") return nt::segment_command(a.positional[0], a.input, a.threads, a.parts, a.outfits);
    if (command == "sweep") return nt::sweep_command(a.positional[0], a.input, a.output, a.threads);
#endif
#ifdef NT_WITH_SYNTH
    if (command == "render") return nt::render_command(a.samples, a.output, a.size);
    if (command == "synth") {
      const nt::Shard shard = choose_shard_or_usage(a.shard);
      nt::SynthArgs s{a.positional[0], a.output,   shard.index, shard.count, a.overrides,
                      a.threads,       a.per_type, a.overwrite, a.quiet};
      return nt::synth_command(s);
    }
#endif
    throw UsageError("unknown command \"" + command + "\"");
  } catch (const UsageError& e) {
    if (commands.has(command))
      std::fprintf(stderr, "neuraltailor %s: %s\n(neuraltailor %s --help for its options)\n", command.c_str(), e.what(),
                   command.c_str());
    else
      std::fprintf(stderr, "neuraltailor: %s\n(neuraltailor --help for usage)\n", e.what());
    return 2;
  } catch (const nt::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const nt::PluginError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "neuraltailor: %s\n", e.what());
    return 2;
  }
}
