// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/runner.hpp"
#include "garment/text.hpp"

#include "garment/atomic_file.hpp"
#include "garment/file_status.hpp"
#include "pipeline/progress.hpp"
#include "pipeline/version.hpp"

#include <fcntl.h>
#include <fnmatch.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <thread>

namespace fs = std::filesystem;

namespace nt {
namespace {

// Case does not matter: a camera's "SCAN.PLY" is a PLY file.
bool matches(const std::string& name, const std::vector<std::string>& globs) {
  for (const auto& g : globs)
    if (fnmatch(g.c_str(), name.c_str(), FNM_CASEFOLD) == 0) return true;
  return false;
}

// What a path is when it is neither a folder nor a regular file.
const char* special_kind(const fs::file_status& st) {
  switch (st.type()) {
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::character:
      return "a character device";
    default:
      return "not a regular file";
  }
}

std::atomic<bool> stop_flag{false};

extern "C" void on_stop_signal(int) {
  stop_flag.store(true);
  static const char message[] =
      "\nstopping: finishing the inputs in flight, then writing the report (press again to abort)\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, message, sizeof message - 1);
}

// "shard-2-of-4": the part of a shard's own file names (report, lock).
std::string shard_name(int index, int count) {
  return "shard-" + std::to_string(index) + "-of-" + std::to_string(count);
}

// One run at a time on an output folder (or on one shard of it): a second run
// would take the first one's staging folders for leftovers and delete them.
// The lock is an flock() on a hidden file, which holds the holder's process id
// for the message of the run it turns away. The kernel releases the lock when
// the process ends, however it ends; a run that ends normally also removes the
// file, so that the outputs of two runs are the same files.
class OutputLock {
  // One locked file. A member, so that a lock already taken is released when
  // the next one fails.
  struct Held {
    int fd = -1;
    fs::path file;
    Held() = default;
    Held(const Held&) = delete;
    Held& operator=(const Held&) = delete;
    ~Held() {
      if (fd < 0) return;
      // Removed only while no one else holds it (a shard's shared lock may
      // still be held by the other shards).
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) ::unlink(file.c_str());
      ::close(fd);
    }
  };

 public:
  OutputLock(const fs::path& output, int shard_index, int shard_count) {
    // Shards of one run share the folder (a shared lock on `.lock`) but never a
    // shard (an exclusive lock on its own file); an unsharded run has it alone.
    if (shard_count > 1) {
      take(shared_, output / ".lock", LOCK_SH, output);
      take(own_, output / (".lock." + shard_name(shard_index, shard_count)), LOCK_EX, output);
    } else {
      take(own_, output / ".lock", LOCK_EX, output);
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(own_.fd, 0) == 0) {
      [[maybe_unused]] const ssize_t n = ::pwrite(own_.fd, pid.data(), pid.size(), 0);
    }
  }

 private:
  static void take(Held& held, const fs::path& file, int how, const fs::path& output) {
    for (;;) {
      const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd < 0)
        throw std::runtime_error("cannot lock the output folder " + output.string() + " (" + file.string() +
                                 "): " + std::strerror(errno));
      if (::flock(fd, how | LOCK_NB) != 0) {
        const int err = errno;
        char pid[32] = {0};
        [[maybe_unused]] const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
        ::close(fd);
        std::string holder(pid);
        while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
        if (err == EWOULDBLOCK)
          throw std::runtime_error("the output folder " + output.string() + " is in use by another run" +
                                   (holder.empty() ? "" : " (process " + holder + ")") +
                                   ": wait for it to finish, or choose another --output");
        throw std::runtime_error("cannot lock the output folder " + output.string() + ": " + std::strerror(err));
      }
      // The file may have been removed by the run that held it between our
      // open and our lock: then the lock is on a file no one else will open.
      struct stat mine {
      }, now{};
      if (::fstat(fd, &mine) == 0 && ::stat(file.c_str(), &now) == 0 && mine.st_ino == now.st_ino &&
          mine.st_dev == now.st_dev) {
        held.fd = fd;
        held.file = file;
        return;
      }
      ::close(fd);
    }
  }
  Held shared_, own_;
};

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
    if (fs::is_directory(st)) {
      if (!fs::is_symlink(entry.symlink_status(sec))) walk(entry.path(), selection, out);
      continue;
    }
    if (!matches(name, selection.include) || matches(name, selection.exclude)) {
      if (!fs::is_regular_file(st)) continue;
      const std::string ext = entry.path().extension().string();
      ++out.passed_over[ext.empty() ? "(no extension)" : ext];
      continue;
    }
    if (fs::is_regular_file(st))
      out.files.push_back(entry.path());
    else  // reading a FIFO would wait forever, a device read without end
      out.unreadable.emplace_back(entry.path(), entry.path().string() + " is " + special_kind(st) + ", not a file");
  }
}

// What a finished input's progress line says after its status: the
// packet's notes (metadata "note.*"), then its warnings ("2 warnings: a; b").
std::string result_line(const InputResult& r) {
  std::vector<std::string> parts;
  for (auto it = r.metadata.lower_bound("note."); it != r.metadata.end() && it->first.rfind("note.", 0) == 0; ++it)
    parts.push_back(it->second);
  if (!r.warnings.empty())
    parts.push_back(std::to_string(r.warnings.size()) + (r.warnings.size() == 1 ? " warning: " : " warnings: ") +
                    join(r.warnings, "; "));
  return join(parts, "; ");
}

}  // namespace

InputList list_inputs(const fs::path& input, const InputSelection& selection) {
  if (const std::string why = missing_reason(input); !why.empty())
    throw std::runtime_error("input " + input.string() + " " + why);
  std::error_code ec;
  const auto status = fs::status(input, ec);
  InputList out;
  if (fs::is_regular_file(status)) {
    out.files.push_back(input);
    return out;
  }
  if (!fs::is_directory(status))
    throw std::runtime_error("input " + input.string() + " is " + special_kind(status) + ", not a file or a folder");
  walk(input, selection, out);
  if (out.files.empty() && out.unreadable.size() == 1 && out.unreadable[0].first == input)
    throw std::runtime_error(out.unreadable[0].second);
  if (out.files.empty() && out.unreadable.empty()) {
    std::string found;
    for (const auto& [ext, n] : out.passed_over)
      found += (found.empty() ? "" : ", ") + ext + " (" + std::to_string(n) + ")";
    throw std::runtime_error("no input files in " + input.string() + ": looked for " + join(selection.include) +
                             (selection.exclude.empty() ? "" : " except " + join(selection.exclude)) + "; found " +
                             (found.empty() ? "no files" : found));
  }
  std::sort(out.files.begin(), out.files.end());
  return out;
}

void install_stop_handlers() {
  stop_flag.store(false);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // a second signal stops the process at once
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

bool stop_requested() { return stop_flag.load(); }

void check_output_outside_input(const fs::path& input, const fs::path& output) {
  std::error_code ec;
  if (!fs::is_directory(input, ec)) return;  // one file: its outputs are never inputs
  const fs::path in = fs::weakly_canonical(fs::absolute(input)), out = fs::weakly_canonical(fs::absolute(output));
  auto o = out.begin();
  for (auto i = in.begin(); i != in.end(); ++i, ++o) {
    if (i->empty()) continue;  // a trailing separator
    if (o == out.end() || *o != *i) return;
  }
  const std::string where = out == in ? " is the input folder" : " is inside the input folder " + input.string();
  throw std::invalid_argument("the output " + output.string() + where +
                              ": a later run would take the results for inputs. Choose an output folder outside it");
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

Shard choose_shard(const std::string& text) {
  Shard s;
  if (text.empty()) {
    if (shard_from_slurm(s.index, s.count) && (s.count < 1 || s.index < 0 || s.index >= s.count))
      throw std::invalid_argument("Slurm's array variables give shard " + std::to_string(s.index) + "/" +
                                  std::to_string(s.count) + ", which is not valid (0 <= I < N)");
    return s;
  }
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.index, &s.count, &extra) != 2 || s.count < 1 || s.index < 0 ||
      s.index >= s.count)
    throw std::invalid_argument("--shard expects I/N with 0 <= I < N, got \"" + text + "\"");
  return s;
}

std::vector<fs::path> output_folders(const fs::path& input_root, const std::vector<fs::path>& inputs,
                                     const fs::path& output_root) {
  // An input's folder is its path without the extension, unless another input
  // needs the same name: one of the same stem ("a.ply", "a.obj"), or one in a
  // folder of that name ("a.obj" beside "a/b.obj"). Those keep their extension.
  std::map<fs::path, int> uses;
  std::set<fs::path> folders;  // every folder that holds an input, relative to the root
  std::vector<fs::path> stems;
  for (const auto& in : inputs) {
    const fs::path rel = relative_id(in, input_root);
    stems.push_back(fs::path(rel).replace_extension());
    ++uses[stems.back()];
    for (fs::path f = rel.parent_path(); !f.empty(); f = f.parent_path()) folders.insert(f);
  }
  std::vector<fs::path> rels;
  for (size_t i = 0; i < inputs.size(); ++i) {
    fs::path rel = stems[i];
    const std::string ext = inputs[i].extension().string();
    if ((uses[rel] > 1 || folders.count(rel)) && !ext.empty()) rel += "_" + ext.substr(1);
    rels.push_back(rel);
  }
  // What is still shared ("x.ply" and "x_ply.obj") is refused before anything runs.
  std::map<fs::path, size_t> owner;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const fs::path folder = output_root / rels[i];
    if (folders.count(rels[i]))
      throw std::invalid_argument("input " + inputs[i].string() + " would write to " + folder.string() +
                                  ", where the results of the inputs in its folder of that name go: rename it");
    const auto [it, fresh] = owner.emplace(rels[i], i);
    if (!fresh)
      throw std::invalid_argument("inputs " + inputs[it->second].string() + " and " + inputs[i].string() +
                                  " would both write to " + folder.string() + ": rename one of them");
  }
  std::vector<fs::path> out;
  for (const auto& rel : rels) out.push_back(output_root / rel);
  return out;
}

RunSummary run_folder(const Pipeline& pipeline, const RunOptions& options) {
  check_output_outside_input(options.input, options.output);
  const InputList listed = list_inputs(options.input, pipeline.inputs());
  const std::vector<fs::path>& all = listed.files;
  const std::vector<fs::path> all_outputs = output_folders(options.input, all, options.output);
  std::vector<Job> jobs;
  for (size_t i = 0; i < all.size(); ++i)
    jobs.push_back(Job{relative_id(all[i], options.input), all[i], all_outputs[i], {}, {}});

  std::vector<InputResult> unreadable;
  if (options.shard_index == 0)  // reported once, by the first shard
    for (const auto& [entry, why] : listed.unreadable) {
      InputResult r;
      r.input = entry;
      r.status = InputStatus::Failed;
      r.error = why;
      std::fprintf(stderr, "failed %s\n", why.c_str());
      unreadable.push_back(r);
    }
  return run_jobs(pipeline, shard(jobs, options.shard_index, options.shard_count), options, std::move(unreadable));
}

namespace {

// The finished entries of the report an earlier run left (output folder,
// relative to the output root ->
// its status, seconds, warnings and metrics), carried through runs that
// skipped them; none when there is no readable report.
std::map<std::string, nlohmann::json> earlier_entries(const fs::path& report) {
  std::map<std::string, nlohmann::json> out;
  std::error_code ec;
  if (!fs::is_regular_file(report, ec)) return out;
  try {
    std::ifstream in(report);
    const nlohmann::json old = nlohmann::json::parse(in);
    const fs::path root = old.at("output").get<std::string>();
    for (const auto& e : old.at("inputs")) {
      if (!e.contains("output")) continue;
      nlohmann::json kept = e.value("status", "") == "skipped" ? e.value("earlier", nlohmann::json()) : e;
      if (kept.is_null()) continue;
      kept.erase("input");
      kept.erase("output");
      out[fs::path(e.at("output").get<std::string>()).lexically_relative(root).string()] = kept;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: %s: the earlier run report is unreadable (%s); its entries are not kept\n",
                 report.string().c_str(), e.what());
  }
  return out;
}

}  // namespace

namespace {

Progress::Mode progress_mode(RunOptions::Progress p) {
  switch (p) {
    case RunOptions::Progress::Auto:
      return Progress::detect();
    case RunOptions::Progress::Bar:
      return Progress::Mode::Bar;
    case RunOptions::Progress::Lines:
      return Progress::Mode::Lines;
    case RunOptions::Progress::Quiet:
      return Progress::Mode::Quiet;
  }
  return Progress::Mode::Lines;
}

// The packet of a job, in a fresh staging folder; none where the job is
// skipped (its output exists) or its staging folder cannot be made (`r` says).
std::optional<Packet> start_packet(const Job& job, bool overwrite, InputResult& r) {
  std::error_code ec;
  if (!overwrite && fs::is_directory(r.output, ec)) {
    r.status = InputStatus::Skipped;
    return std::nullopt;
  }
  Packet packet;
  packet.id = job.id;
  packet.source = job.source;
  packet.metadata = job.metadata;
  packet.design = job.design;
  packet.output_dir = staging_folder(r.output);
  try {
    remove_quietly(packet.output_dir);  // left over from an interrupted run
    fs::create_directories(packet.output_dir);
  } catch (const std::exception& e) {
    r.status = InputStatus::Failed;
    r.error = e.what();
    return std::nullopt;
  }
  return packet;
}

// A packet the pipeline is done with: its staging folder published as the
// output (ok) or removed (failed, with `error`).
void finish_packet(const Packet& packet, std::string error, double seconds, InputResult& r) {
  r.metadata = packet.metadata;
  if (error.empty()) {
    try {
      publish(packet.output_dir, r.output);
      r.status = InputStatus::Ok;
      for (const Warning& w : packet.warnings) r.warnings.push_back(w.text);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (!error.empty()) {
    remove_quietly(packet.output_dir);
    r.status = InputStatus::Failed;
    r.error = error;
  }
  r.seconds = seconds;
  r.metrics = packet.metrics;
}

// Jobs [begin, end) through the stages together, each with its own staging
// folder, result and error.
void run_batch(const Pipeline& pipeline, const std::vector<Job>& jobs, size_t begin, size_t end,
               const RunOptions& options, InputResult* results, Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<size_t> todo;
  std::vector<Packet> packets;
  for (size_t i = begin; i < end; ++i) {
    std::optional<Packet> packet = start_packet(jobs[i], options.overwrite, results[i]);
    if (!packet) {
      progress.done(jobs[i].id, status_name(results[i].status), 0, results[i].error);
      continue;
    }
    todo.push_back(i);
    packets.push_back(std::move(*packet));
  }
  if (packets.empty()) return;
  const std::vector<std::string> errors = pipeline.run(packets);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / double(packets.size());
  for (size_t k = 0; k < todo.size(); ++k) {
    InputResult& r = results[todo[k]];
    finish_packet(packets[k], errors[k], seconds, r);
    progress.done(jobs[todo[k]].id, status_name(r.status), r.seconds,
                  r.error.empty() ? result_line(r) : r.error);
  }
}

// run_report.json (or its shard's), keeping what an earlier run found for the
// inputs this one skips; counts the results into `summary`.
nlohmann::json run_report(const Pipeline& pipeline, const RunOptions& options, int threads, RunSummary& summary) {
  nlohmann::json report;
  report["neuraltailor"] = NT_VERSION;
  report["config"] = pipeline.file();
  if (!options.input.empty()) report["input"] = options.input.string();
  report["output"] = options.output.string();
  report["shard"] = {{"index", options.shard_index}, {"count", options.shard_count}};
  report["threads"] = threads;
  report["batch"] = std::max(1, options.batch);
  const std::map<std::string, nlohmann::json> before = earlier_entries(summary.report);
  report["inputs"] = nlohmann::json::array();
  for (const auto& r : summary.results) {
    switch (r.status) {
      case InputStatus::Ok:
        ++summary.ok;
        break;
      case InputStatus::Skipped:
        ++summary.skipped;
        break;
      case InputStatus::NotRun:
        ++summary.not_run;
        break;
      case InputStatus::Failed:
        ++summary.failed;
        break;
    }
    nlohmann::json j = {{"input", r.input.string()},
                        {"output", r.output.string()},
                        {"status", status_name(r.status)},
                        {"seconds", r.seconds}};
    if (!r.error.empty()) j["error"] = r.error;
    if (!r.warnings.empty()) j["warnings"] = r.warnings;
    if (!r.metrics.empty()) j["metrics"] = r.metrics;
    if (r.status == InputStatus::Skipped)
      if (const auto it = before.find(r.output.lexically_relative(options.output).string()); it != before.end())
        j["earlier"] = it->second;
    report["inputs"].push_back(j);
  }
  report["counts"] = {{"ok", summary.ok}, {"skipped", summary.skipped}, {"failed", summary.failed}};
  if (summary.not_run) {
    report["counts"]["not_run"] = summary.not_run;
    report["interrupted"] = true;
  }
  return report;
}

}  // namespace

const char* status_name(InputStatus s) {
  switch (s) {
    case InputStatus::Ok:
      return "ok";
    case InputStatus::Skipped:
      return "skipped";
    case InputStatus::Failed:
      return "failed";
    case InputStatus::NotRun:
      return "not run";
  }
  return "?";
}

RunSummary run_jobs(const Pipeline& pipeline, const std::vector<Job>& mine, const RunOptions& options,
                    std::vector<InputResult> earlier) {
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(options.output);
  const OutputLock lock(options.output, options.shard_index, options.shard_count);
  RunSummary summary;
  summary.results = std::move(earlier);
  const size_t first = summary.results.size();
  summary.results.resize(first + mine.size());
  InputResult* results = summary.results.data() + first;  // one per job
  for (size_t i = 0; i < mine.size(); ++i) {
    results[i].input = mine[i].source.empty() ? fs::path(mine[i].id) : mine[i].source;
    results[i].output = mine[i].output;
  }
  Progress progress(mine.size(), progress_mode(options.progress));

  // Each thread takes `batch` jobs at a time; what is not started when a stop
  // is asked for stays for the next run.
  const size_t batch = size_t(std::max(1, options.batch));
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t begin = next.fetch_add(batch); begin < mine.size(); begin = next.fetch_add(batch)) {
      const size_t end = std::min(mine.size(), begin + batch);
      if (stop_requested()) continue;  // results stay "not run"
      run_batch(pipeline, mine, begin, end, options, results, progress);
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, int(std::max<size_t>(mine.size(), 1))));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  progress.finish();

  summary.report =
      options.output / (options.shard_count > 1
                            ? "run_report." + shard_name(options.shard_index, options.shard_count) + ".json"
                            : std::string("run_report.json"));
  nlohmann::json report = run_report(pipeline, options, threads, summary);
  report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // File names are bytes, JSON strings UTF-8: a name that is not valid UTF-8
  // is written with U+FFFD in place of its bad bytes rather than losing the report.
  write_file_atomic(summary.report, report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  return summary;
}

MergedReport merge_shard_reports(const fs::path& output) {
  std::map<int, fs::path> files;
  int count = 0;
  std::error_code ec;
  for (fs::directory_iterator it(output, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    int index = -1, n = -1;
    char tail = 0;
    if (std::sscanf(name.c_str(), "run_report.shard-%d-of-%d.jso%c", &index, &n, &tail) != 3 || tail != 'n' ||
        name != "run_report." + shard_name(index, n) + ".json")
      continue;
    if (count != 0 && n != count)
      throw std::invalid_argument("the shard reports in " + output.string() + " are of runs in " +
                                  std::to_string(count) + " and in " + std::to_string(n) +
                                  " shards: remove those of the older run");
    count = n;
    files[index] = it->path();
  }
  if (ec) throw std::runtime_error("cannot read " + output.string() + ": " + ec.message());
  if (files.empty())
    throw std::invalid_argument("no shard reports (run_report.shard-I-of-N.json) in " + output.string());
  std::vector<std::string> missing;
  for (int i = 0; i < count; ++i)
    if (!files.count(i)) missing.push_back(std::to_string(i));
  if (!missing.empty())
    throw std::invalid_argument("shard" + std::string(missing.size() > 1 ? "s " : " ") + join(missing) + " of " +
                                std::to_string(count) + " in " + output.string() +
                                " wrote no report yet (still running, or stopped before it could?)");
  MergedReport merged;
  merged.shards = count;
  nlohmann::json report, inputs = nlohmann::json::array(), sources = nlohmann::json::array();
  double seconds = 0;
  bool interrupted = false;
  for (const auto& [index, file] : files) {
    nlohmann::json shard;
    try {
      std::ifstream in(file);
      shard = nlohmann::json::parse(in);
      if (!shard.contains("inputs") || !shard["inputs"].is_array() || !shard.contains("counts"))
        throw std::runtime_error("no inputs and counts");
    } catch (const std::exception& e) {
      throw std::runtime_error(file.string() + ": not a run report (" + e.what() + ")");
    }
    if (report.is_null()) {
      report = shard;
      report.erase("inputs");
      report.erase("seconds");
    } else if (shard.value("config", "") != report.value("config", "")) {
      throw std::invalid_argument(file.string() + " is of config " + shard.value("config", "?") + ", " +
                                  files.begin()->second.string() + " of " + report.value("config", "?") +
                                  ": not one run");
    }
    for (auto& entry : shard["inputs"]) inputs.push_back(entry);
    const auto& c = shard["counts"];
    merged.ok += c.value("ok", 0);
    merged.skipped += c.value("skipped", 0);
    merged.failed += c.value("failed", 0);
    merged.not_run += c.value("not_run", 0);
    seconds = std::max(seconds, shard.value("seconds", 0.0));
    interrupted = interrupted || shard.value("interrupted", false);
    sources.push_back(file.filename().string());
  }
  std::stable_sort(inputs.begin(), inputs.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.value("input", "") < b.value("input", "");
  });
  report["shard"] = {{"merged", count}};
  report["merged_from"] = sources;
  report["inputs"] = inputs;
  report["counts"] = {{"ok", merged.ok}, {"skipped", merged.skipped}, {"failed", merged.failed}};
  if (merged.not_run) report["counts"]["not_run"] = merged.not_run;
  if (interrupted) report["interrupted"] = true;
  report["seconds"] = seconds;  // the longest shard's
  merged.file = output / "run_report.json";
  write_file_atomic(merged.file, report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  return merged;
}

}  // namespace nt
