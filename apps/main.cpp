// The neuraltailor command: run a pipeline over scans, check a configuration,
// list the stages.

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
  neuraltailor validate CONFIG [--set S.O=V ...]
      Check a configuration (stages, options, the chain) without running it.
  neuraltailor stages [--verbose]
      List the registered stages; --verbose adds every option with its type,
      default and help.
  neuraltailor synth CONFIG --output DIR [--per-type N] [--threads N] [--shard I/N]
      Generate synthetic garments as a dataset (configs/synth/dataset.yaml):
      every garment type of the config's `dataset:` block, sampled, draped on
      the body and written in the dataset layout, with split.json. Resumable:
      finished samples are kept. --per-type N makes N samples of every type.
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

struct Args {
  std::vector<std::string> positional;
  std::vector<std::string> overrides;
  std::string input, output, shard, mesh = "sim", config = "configs/neuraltailor.yaml";
  int threads = 1, per_type = -1, size = 320, batch = 1, nproc = 1;
  double noise = 0;
  bool overwrite = false, verbose = false, quiet = false, validation = false, drape = false;
};

Args parse(int argc, char** argv, int first) {
  Args a;
  auto value = [&](int& i, const char* flag) -> std::string {
    if (i + 1 >= argc) throw UsageError(std::string(flag) + " needs a value");
    return argv[++i];
  };
  auto number = [&](int& i, const char* flag, long lo, long hi) {
    const std::string t = value(i, flag);
    char* end = nullptr;
    const long n = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end || n < lo || n > hi)
      throw UsageError(std::string(flag) + " expects a whole number from " + std::to_string(lo) + " to " +
                       std::to_string(hi) + ", got \"" + t + "\"");
    return int(n);
  };
  for (int i = first; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--input") a.input = value(i, "--input");
    else if (s == "--output") a.output = value(i, "--output");
    else if (s == "--set") a.overrides.push_back(value(i, "--set"));
    else if (s == "--shard") a.shard = value(i, "--shard");
    else if (s == "--mesh") a.mesh = value(i, "--mesh");
    else if (s == "--threads") a.threads = number(i, "--threads", 1, 256);
    else if (s == "--batch") a.batch = number(i, "--batch", 1, 4096);
    else if (s == "--nproc") a.nproc = number(i, "--nproc", 1, 64);
    else if (s == "--per-type") a.per_type = number(i, "--per-type", 0, 1000000);
    else if (s == "--size") a.size = number(i, "--size", 32, 4096);
    else if (s == "--noise") {
      const std::string t = value(i, "--noise");
      char* end = nullptr;
      a.noise = std::strtod(t.c_str(), &end);
      if (t.empty() || *end || !(a.noise >= 0 && a.noise <= 100))
        throw UsageError("--noise expects a sigma in cm from 0 to 100, got \"" + t + "\"");
    }
    else if (s == "--config") a.config = value(i, "--config");
    else if (s == "--drape") a.drape = true;
    else if (s == "--validation") a.validation = true;
    else if (s == "--overwrite") a.overwrite = true;
    else if (s == "--verbose" || s == "-v") a.verbose = true;
    else if (s == "--quiet" || s == "-q") a.quiet = true;
    else if (s.rfind("--", 0) == 0) throw UsageError("unknown option " + s);
    else a.positional.push_back(s);
  }
  return a;
}

void parse_shard(const std::string& text, nt::RunOptions& o) {
  int i = 0, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &extra) != 2 || n < 1 || i < 0 || i >= n)
    throw UsageError("--shard expects I/N with 0 <= I < N, got \"" + text + "\"");
  o.shard_index = i;
  o.shard_count = n;
}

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

int run(const Args& a) {
  if (a.positional.size() != 1) throw UsageError("run takes one CONFIG");
  if (a.input.empty() || a.output.empty()) throw UsageError("run needs --input and --output");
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
  if (!a.shard.empty()) parse_shard(a.shard, o);
  else if (nt::shard_from_slurm(o.shard_index, o.shard_count) &&
           (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count))
    throw UsageError("Slurm array variables give shard " + std::to_string(o.shard_index) + "/" +
                     std::to_string(o.shard_count) + ", which is not valid");
  nt::install_stop_handlers();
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
  // OpenMP reads its wait policy when it loads, before main: with the default
  // (spinning) policy and a busy second core, torch ran 10x slower here. Start
  // again with the passive policy unless the user chose one.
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
        std::fprintf(stderr, "neuraltailor: unknown command \"%s\"\n(neuraltailor --help for usage)\n", command.c_str());
        return 2;
      }
      std::fputs(usage.c_str(), stdout);
      return 0;
    }
  if (command == "--version") {
    std::printf("neuraltailor %s (plugin ABI %d)\n", NT_VERSION, NT_ABI_VERSION);
    return 0;
  }
  try {
    nt::Registry::instance().load_plugins_from_environment();
    const Args a = parse(argc, argv, 2);
    if (command == "stages") return list_stages(a.verbose);
    if (command == "validate") {
      if (a.positional.size() != 1) throw UsageError("validate takes one CONFIG");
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
#ifdef NT_WITH_NN
    if (command == "train") {
      if (a.positional.size() != 1 || a.output.empty()) throw UsageError("train takes one CONFIG and --output MODEL_DIR");
      return nt::train_command(a.positional[0], a.output, a.overrides, a.nproc, std::vector<std::string>(argv, argv + argc));
    }
    if (command == "eval") {
      if (a.positional.size() != 1 || a.input.empty()) throw UsageError("eval takes one MODEL_DIR and --input DATASET");
      if (a.mesh != "sim" && a.mesh != "scan_imitation") throw UsageError("--mesh is sim or scan_imitation");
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
    if (command == "compare") {
      if (a.positional.size() != 2) throw UsageError("compare takes PREDICTED and TRUTH (specification.json files)");
      return nt::compare_command(a.positional[0], a.positional[1]);
    }
    if (command == "seams") {
      if (a.positional.size() != 1 || a.input.empty()) throw UsageError("seams takes one MODEL_DIR and --input DATASET");
      return nt::seams_command(a.positional[0], a.input);
    }
    if (command == "sweep") {
      if (a.positional.size() != 1 || a.input.empty() || a.output.empty())
        throw UsageError("sweep takes one CONFIG, --input DATASET and --output DIR");
      return nt::sweep_command(a.positional[0], a.input, a.output, a.threads);
    }
#endif
#ifdef NT_WITH_SYNTH
    if (command == "render") {
      if (a.positional.empty() || a.output.empty()) throw UsageError("render takes SAMPLE... and --output DIR");
      return nt::render_command(a.positional, a.output, a.size);
    }
    if (command == "synth") {
      if (a.positional.size() != 1 || a.output.empty()) throw UsageError("synth takes one CONFIG and --output DIR");
      nt::SynthArgs s{a.positional[0], a.output, a.shard, a.overrides, a.threads, a.per_type, a.overwrite, a.quiet};
      return nt::synth_command(s);
    }
#endif
    throw UsageError("unknown command \"" + command + "\"");
  } catch (const UsageError& e) {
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
