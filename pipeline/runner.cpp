#include "pipeline/runner.hpp"

#include "garment/atomic_file.hpp"
#include "pipeline/progress.hpp"
#include "pipeline/version.hpp"

#include <fnmatch.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <map>
#include <thread>

namespace fs = std::filesystem;

namespace nt {
namespace {

bool matches(const std::string& name, const std::vector<std::string>& globs) {
  for (const auto& g : globs)
    if (fnmatch(g.c_str(), name.c_str(), 0) == 0) return true;
  return false;
}

// Staging and retired folders sit beside the final one and start with a dot, so
// that a folder walk of the output never takes them for results.
fs::path staging_folder(const fs::path& final_dir) {
  return final_dir.parent_path() / ("." + final_dir.filename().string() + ".partial");
}
fs::path retired_folder(const fs::path& final_dir) {
  return final_dir.parent_path() / ("." + final_dir.filename().string() + ".old");
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
}

// Put a finished staging folder in place of `final_dir` (replacing an old one).
void publish(const fs::path& staging, const fs::path& final_dir) {
  std::error_code ec;
  if (fs::exists(final_dir, ec)) {
    const fs::path old = retired_folder(final_dir);
    remove_quietly(old);
    fs::rename(final_dir, old);
    fs::rename(staging, final_dir);
    remove_quietly(old);
  } else {
    fs::rename(staging, final_dir);
  }
}

std::string relative_id(const fs::path& input, const fs::path& root) {
  if (input == root) return input.filename().string();  // a single file given as the input
  return input.lexically_relative(root).generic_string();
}

}  // namespace

namespace {

void walk(const fs::path& folder, const InputSelection& selection, InputList& out) {
  std::error_code ec;
  std::vector<fs::directory_entry> entries;
  fs::directory_iterator it(folder, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) entries.push_back(*it);
  if (ec) {
    out.unreadable.emplace_back(folder, "cannot read folder " + folder.string() + ": " + ec.message());
    return;
  }
  std::sort(entries.begin(), entries.end());
  for (const auto& entry : entries) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden entries, and our own staging folders
    std::error_code sec;
    const auto st = fs::status(entry.path(), sec);
    if (sec) {
      if (matches(name, selection.include))
        out.unreadable.emplace_back(entry.path(), "cannot read " + entry.path().string() + ": " + sec.message());
      continue;
    }
    if (fs::is_directory(st) && !fs::is_symlink(entry.symlink_status(sec))) walk(entry.path(), selection, out);
    else if (fs::is_regular_file(st) && matches(name, selection.include) && !matches(name, selection.exclude))
      out.files.push_back(entry.path());
  }
}

}  // namespace

InputList list_inputs(const fs::path& input, const InputSelection& selection) {
  std::error_code ec;
  const auto status = fs::status(input, ec);
  if (ec || !fs::exists(status)) throw std::runtime_error("input " + input.string() + " does not exist");
  InputList out;
  if (!fs::is_directory(status)) {
    out.files.push_back(input);
    return out;
  }
  walk(input, selection, out);
  if (out.files.empty() && out.unreadable.size() == 1 && out.unreadable[0].first == input)
    throw std::runtime_error(out.unreadable[0].second);
  std::sort(out.files.begin(), out.files.end());
  return out;
}

void check_shard(int index, int count) {
  if (count < 1 || index < 0 || index >= count)
    throw std::invalid_argument("shard " + std::to_string(index) + "/" + std::to_string(count) +
                                " is not valid: expected 0 <= I < N");
}

bool shard_from_slurm(int& index, int& count) {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* n = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !n) return false;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  index = std::atoi(id) - (min ? std::atoi(min) : 0);
  count = std::atoi(n);
  return true;
}

std::vector<fs::path> output_folders(const fs::path& input_root, const std::vector<fs::path>& inputs,
                                     const fs::path& output_root) {
  std::map<fs::path, int> uses;
  std::vector<fs::path> stems;
  for (const auto& in : inputs) {
    fs::path rel = fs::path(relative_id(in, input_root)).replace_extension();
    stems.push_back(rel);
    ++uses[rel];
  }
  std::vector<fs::path> out;
  for (size_t i = 0; i < inputs.size(); ++i) {
    fs::path rel = stems[i];
    if (uses[rel] > 1) rel += "_" + inputs[i].extension().string().substr(1);
    out.push_back(output_root / rel);
  }
  return out;
}

RunSummary run_folder(const Pipeline& pipeline, const RunOptions& options) {
  const InputList listed = list_inputs(options.input, pipeline.inputs());
  const std::vector<fs::path>& all = listed.files;
  const std::vector<fs::path> all_outputs = output_folders(options.input, all, options.output);
  std::vector<Job> jobs;
  for (size_t i = 0; i < all.size(); ++i) jobs.push_back(Job{relative_id(all[i], options.input), all[i], all_outputs[i], {}});

  std::vector<InputResult> unreadable;
  if (options.shard_index == 0)  // reported once, by the first shard
    for (const auto& [entry, why] : listed.unreadable) {
      InputResult r;
      r.input = entry;
      r.status = "failed";
      r.error = why;
      std::fprintf(stderr, "failed %s\n", why.c_str());
      unreadable.push_back(r);
    }
  return run_jobs(pipeline, shard(jobs, options.shard_index, options.shard_count), options, std::move(unreadable));
}

RunSummary run_jobs(const Pipeline& pipeline, const std::vector<Job>& mine, const RunOptions& options,
                    std::vector<InputResult> earlier) {
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(options.output);
  RunSummary summary;
  summary.results = std::move(earlier);
  const size_t first = summary.results.size();
  summary.results.resize(first + mine.size());
  auto mode = Progress::Mode::Lines;
  switch (options.progress) {
    case RunOptions::Progress::Auto: mode = Progress::detect(); break;
    case RunOptions::Progress::Bar: mode = Progress::Mode::Bar; break;
    case RunOptions::Progress::Lines: mode = Progress::Mode::Lines; break;
    case RunOptions::Progress::Quiet: mode = Progress::Mode::Quiet; break;
  }
  Progress progress(mine.size(), mode);

  // Each thread takes `batch` inputs at a time through the stages together;
  // every input keeps its own staging folder, result and error.
  const size_t batch = size_t(std::max(1, options.batch));
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t begin = next.fetch_add(batch); begin < mine.size(); begin = next.fetch_add(batch)) {
      const size_t end = std::min(mine.size(), begin + batch);
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<size_t> todo;
      std::vector<Packet> packets;
      for (size_t i = begin; i < end; ++i) {
        InputResult& r = summary.results[first + i];
        const Job& job = mine[i];
        r.input = job.source.empty() ? fs::path(job.id) : job.source;
        r.output = job.output;
        std::error_code ec;
        if (!options.overwrite && fs::is_directory(r.output, ec)) {
          r.status = "skipped";
          progress.done(job.id, r.status, 0, r.error);
          continue;
        }
        Packet packet;
        packet.id = job.id;
        packet.source = job.source;
        packet.metadata = job.metadata;
        packet.output_dir = staging_folder(r.output);
        try {
          remove_quietly(packet.output_dir);  // left over from an interrupted run
          fs::create_directories(packet.output_dir);
        } catch (const std::exception& e) {
          r.status = "failed";
          r.error = e.what();
          progress.done(job.id, r.status, 0, r.error);
          continue;
        }
        todo.push_back(i);
        packets.push_back(std::move(packet));
      }
      if (packets.empty()) continue;
      std::vector<std::string> errors = pipeline.run(packets);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / double(packets.size());
      for (size_t k = 0; k < todo.size(); ++k) {
        InputResult& r = summary.results[first + todo[k]];
        Packet& packet = packets[k];
        r.metadata = packet.metadata;
        if (errors[k].empty()) {
          try {
            publish(packet.output_dir, r.output);
            r.status = "ok";
            r.warnings = packet.warnings;
          } catch (const std::exception& e) {
            errors[k] = e.what();
          }
        }
        if (!errors[k].empty()) {
          remove_quietly(packet.output_dir);
          r.status = "failed";
          r.error = errors[k];
        }
        r.seconds = seconds;
        progress.done(mine[todo[k]].id, r.status, r.seconds, r.error);
      }
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, int(std::max<size_t>(mine.size(), 1))));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  progress.finish();

  nlohmann::json report;
  report["neuraltailor"] = NT_VERSION;
  report["config"] = pipeline.file();
  if (!options.input.empty()) report["input"] = options.input.string();
  report["output"] = options.output.string();
  report["shard"] = {{"index", options.shard_index}, {"count", options.shard_count}};
  report["threads"] = threads;
  report["batch"] = int(batch);
  report["inputs"] = nlohmann::json::array();
  for (const auto& r : summary.results) {
    if (r.status == "ok") ++summary.ok;
    else if (r.status == "skipped") ++summary.skipped;
    else ++summary.failed;
    nlohmann::json j = {{"input", r.input.string()}, {"output", r.output.string()}, {"status", r.status},
                        {"seconds", r.seconds}};
    if (!r.error.empty()) j["error"] = r.error;
    if (!r.warnings.empty()) j["warnings"] = r.warnings;
    report["inputs"].push_back(j);
  }
  report["counts"] = {{"ok", summary.ok}, {"skipped", summary.skipped}, {"failed", summary.failed}};
  report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string name = options.shard_count > 1 ? "run_report.shard-" + std::to_string(options.shard_index) +
                                                         "-of-" + std::to_string(options.shard_count) + ".json"
                                                   : "run_report.json";
  summary.report = options.output / name;
  write_file_atomic(summary.report, report.dump(2) + "\n");
  return summary;
}

}  // namespace nt
