#pragma once
// Running a pipeline over a folder of inputs: a sorted recursive walk, one output
// folder per input written all at once (a staging folder renamed into place),
// completed inputs skipped, bad inputs reported and passed over, a JSON report.

#include "pipeline/pipeline.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace nt {

struct RunOptions {
  std::filesystem::path input;   // a folder or one file
  std::filesystem::path output;  // the output root
  int threads = 1;
  int shard_index = 0;  // 0-based
  int shard_count = 1;
  bool overwrite = false;
  enum class Progress { Auto, Bar, Lines, Quiet } progress = Progress::Auto;
};

struct InputResult {
  std::filesystem::path input;
  std::filesystem::path output;
  std::string status;  // "ok", "skipped", "failed"
  double seconds = 0;
  std::string error;
  std::vector<std::string> warnings;
};

struct RunSummary {
  std::vector<InputResult> results;
  std::filesystem::path report;
  int ok = 0, skipped = 0, failed = 0;
};

struct InputList {
  std::vector<std::filesystem::path> files;  // sorted
  std::vector<std::pair<std::filesystem::path, std::string>> unreadable;  // entry, why
};

// The inputs under `input` (sorted, recursive) that match the selection; a single
// file is taken as it is. Folders and entries that cannot be read are listed with
// the reason, so that a run can report them and go on. Throws std::runtime_error
// when `input` itself does not exist or cannot be read.
InputList list_inputs(const std::filesystem::path& input, const InputSelection& selection);

// A deterministic slice of a sorted list: every count-th item starting at index.
std::vector<std::filesystem::path> shard(const std::vector<std::filesystem::path>& all, int index, int count);

// Shard from Slurm's array variables (SLURM_ARRAY_TASK_ID/MIN/COUNT), if they are set.
bool shard_from_slurm(int& index, int& count);

// Output folder of each input: its path below the input root without extension;
// two inputs that would share one keep their extension ("a_ply", "a_obj").
std::vector<std::filesystem::path> output_folders(const std::filesystem::path& input_root,
                                                  const std::vector<std::filesystem::path>& inputs,
                                                  const std::filesystem::path& output_root);

RunSummary run_folder(const Pipeline& pipeline, const RunOptions& options);

}  // namespace nt
