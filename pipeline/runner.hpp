// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Running a pipeline over a folder of inputs: a sorted recursive walk, one output
// folder per input written all at once (a staging folder renamed into place),
// completed inputs skipped, bad inputs reported and passed over, a JSON report.

#include "pipeline/packet.hpp"
#include "pipeline/pipeline.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nt {

struct RunOptions {
  std::filesystem::path input;   // a folder or one file
  std::filesystem::path output;  // the output root
  int threads = 1;
  int batch = 1;        // inputs each thread takes through the stages together
  int shard_index = 0;  // 0-based
  int shard_count = 1;
  bool overwrite = false;
  enum class Progress { Auto, Bar, Lines, Quiet } progress = Progress::Auto;
};

// What became of one input: "not run" until it is taken (and for good when
// the run was stopped first).
enum class InputStatus { NotRun, Ok, Skipped, Failed };
const char* status_name(InputStatus status);  // "ok", "skipped", "failed", "not run": run_report.json's words

struct InputResult {
  std::filesystem::path input;
  std::filesystem::path output;
  InputStatus status = InputStatus::NotRun;
  double seconds = 0;
  std::string error;
  std::vector<std::string> warnings;
  std::map<std::string, std::string> metadata;  // the packet's, at the end
  std::map<std::string, double> metrics;        // the packet's numbers (run_report.json "metrics")
};

struct RunSummary {
  std::vector<InputResult> results;
  std::filesystem::path report;
  int ok = 0, skipped = 0, failed = 0, not_run = 0;
};

struct InputList {
  std::vector<std::filesystem::path> files;                               // sorted
  std::vector<std::pair<std::filesystem::path, std::string>> unreadable;  // entry, why
  std::map<std::string, int> passed_over;  // extension -> files that did not match the selection
};

// The inputs under `input` (sorted, recursive) that match the selection; a single
// file is taken as it is. Folders and entries that cannot be read are listed with
// the reason, so that a run can report them and go on; so are FIFOs, sockets and
// devices, which are never read. Names match whatever their case. Throws
// std::runtime_error when `input` itself does not exist, cannot be read, is not a
// file or a folder, or holds no input file at all (naming what it looked for
// and the extensions it found).
InputList list_inputs(const std::filesystem::path& input, const InputSelection& selection);

// A deterministic slice of a sorted list: every count-th item starting at index.
void check_shard(int index, int count);  // throws std::invalid_argument unless 0 <= index < count
template <class T>
std::vector<T> shard(const std::vector<T>& all, int index, int count) {
  check_shard(index, count);
  std::vector<T> out;
  for (size_t i = size_t(index); i < all.size(); i += size_t(count)) out.push_back(all[i]);
  return out;
}

// Shard from Slurm's array variables (SLURM_ARRAY_TASK_ID/MIN/COUNT), if they are set.
bool shard_from_slurm(int& index, int& count);

// The shard a command takes (every command with --shard reads it so): "I/N"
// with 0 <= I < N; with no text, Slurm's array variables where they are set,
// else the whole list (0/1). Throws std::invalid_argument saying what is wrong.
struct Shard {
  int index = 0, count = 1;
};
Shard choose_shard(const std::string& text);

// Output folder of each input: its path below the input root without extension;
// inputs that would share one keep their extension ("a_ply", "a_obj"), as does a
// file beside a folder of its own name ("a.obj" and "a/b.obj" give "a_obj" and
// "a/b"). Throws std::invalid_argument, naming both, for two inputs that still
// share a folder.
std::vector<std::filesystem::path> output_folders(const std::filesystem::path& input_root,
                                                  const std::vector<std::filesystem::path>& inputs,
                                                  const std::filesystem::path& output_root);

// Throws std::invalid_argument when `output` is the folder `input` or inside it.
void check_output_outside_input(const std::filesystem::path& input, const std::filesystem::path& output);

// Runs every input in the list. The output folder is locked for the run (for a
// shard: that shard of it); a second run on it fails at once, naming the first.
RunSummary run_folder(const Pipeline& pipeline, const RunOptions& options);

// SIGINT and SIGTERM ask a run to stop: it finishes the inputs in flight, marks
// the others "not run" and writes its report; a second signal ends the process.
void install_stop_handlers();
bool stop_requested();

// One unit of work that is not (only) an input file: a synthetic sample, say.
struct Job {
  std::string id;                               // the packet id (seeds are derived from it)
  std::filesystem::path source;                 // may be empty
  std::filesystem::path output;                 // the output folder
  std::map<std::string, std::string> metadata;  // copied into the packet
  std::optional<Design> design;                 // copied into the packet
};

// The reports of a sharded run's shards (run_report.shard-I-of-N.json in
// `output`) as one run_report.json: every input of every shard, sorted, and
// the counts summed. Throws std::invalid_argument when there are no shard
// reports, when some of the N are missing (naming them), or when they are of
// different runs (another N, another config); std::runtime_error naming a
// file that is not a report.
struct MergedReport {
  std::filesystem::path file;  // the run_report.json written
  int shards = 0, ok = 0, skipped = 0, failed = 0, not_run = 0;
};
MergedReport merge_shard_reports(const std::filesystem::path& output);

// Run the pipeline on each job, as run_folder does for files (threads, skip,
// staging folders, progress, the report). `earlier` results are reported first.
RunSummary run_jobs(const Pipeline& pipeline, const std::vector<Job>& jobs, const RunOptions& options,
                    std::vector<InputResult> earlier = {});

}  // namespace nt
