// SPDX-License-Identifier: BSD-3-Clause
// The folder runner: skip and resume, going on past a bad input, shards.
#include "fake_stages.hpp"

#include "pipeline/pipeline.hpp"
#include "pipeline/runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace nt {
namespace {

struct RunnerTest : ::testing::Test {
  fs::path dir = test::temp_dir("runner");
  fs::path in = dir / "in", out = dir / "out";
  Pipeline pipeline = [&] {
    test::write_text(dir / "c.yaml", "inputs: {include: ['*.txt']}\npipeline:\n  - stage: test.read_text\n");
    return Pipeline::load(dir / "c.yaml");
  }();

  RunOptions options(int batch = 1) const {
    RunOptions o;
    o.input = in;
    o.output = out;
    o.batch = batch;
    o.progress = RunOptions::Progress::Quiet;
    return o;
  }
  RunSummary run(bool overwrite = false, int index = 0, int count = 1, int threads = 1) {
    RunOptions o = options();
    o.overwrite = overwrite;
    o.shard_index = index;
    o.shard_count = count;
    o.threads = threads;
    return run_folder(pipeline, o);
  }
  // The message of the Error that f throws, or "no error".
  template <class Error, class F>
  static std::string message_of(F&& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }
  static std::string read(const fs::path& f) {
    std::ifstream s(f);
    return std::string(std::istreambuf_iterator<char>(s), {});
  }
};

TEST_F(RunnerTest, WalksSortedRecursivelyAndSelects) {
  test::write_text(in / "b.txt", "b");
  test::write_text(in / "a" / "z.txt", "z");
  test::write_text(in / "a" / "y_segmentation.txt", "labels");
  test::write_text(in / "a" / "notes.md", "no");
  test::write_text(in / ".hidden" / "h.txt", "no");
  const InputList l = list_inputs(in, InputSelection{});
  ASSERT_EQ(l.files.size(), 2u);
  EXPECT_EQ(l.files[0], in / "a" / "z.txt");
  EXPECT_EQ(l.files[1], in / "b.txt");
  EXPECT_TRUE(l.unreadable.empty());
}

TEST_F(RunnerTest, SkipsCompletedInputsUnlessOverwrite) {
  for (const char* n : {"a.txt", "b.txt", "sub/c.txt"}) test::write_text(in / n, std::string("content of ") + n);
  const int before = test::text_runs;
  RunSummary s = run();
  EXPECT_EQ(s.ok, 3);
  EXPECT_EQ(test::text_runs - before, 3);
  EXPECT_EQ(read(out / "sub" / "c" / "copy.txt"), "content of sub/c.txt");
  s = run();
  EXPECT_EQ(s.skipped, 3);
  EXPECT_EQ(s.ok, 0);
  EXPECT_EQ(test::text_runs - before, 3);
  test::write_text(in / "b.txt", "changed");
  s = run(/*overwrite=*/true);
  EXPECT_EQ(s.ok, 3);
  EXPECT_EQ(read(out / "b" / "copy.txt"), "changed");
  EXPECT_FALSE(fs::exists(out / ".b.old"));
}

TEST_F(RunnerTest, ARunThatSkipsInputsKeepsWhatTheEarlierRunReportedOfThem) {
  test::write_text(in / "a.txt", "a");
  test::write_text(in / "b.txt", "b");
  run();
  auto first = nlohmann::json::parse(read(out / "run_report.json"));
  ASSERT_EQ(first["inputs"][0]["status"], "ok");
  const double seconds = first["inputs"][0]["seconds"];
  // A third input, then a run and one more: a and b were done two runs ago.
  test::write_text(in / "c.txt", "c");
  run();
  run();
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  ASSERT_EQ(report["inputs"].size(), 3u);
  for (const auto& e : report["inputs"]) {
    EXPECT_EQ(e["status"], "skipped");
    ASSERT_TRUE(e.contains("earlier")) << e.dump();
    EXPECT_EQ(e["earlier"]["status"], "ok");
    EXPECT_FALSE(e["earlier"].contains("earlier"));  // one level, however many runs skipped it
  }
  EXPECT_EQ(report["inputs"][0]["earlier"]["seconds"].get<double>(), seconds);
  EXPECT_EQ(report["counts"]["skipped"], 3);
  // An unreadable earlier report loses nothing of this run.
  test::write_text(out / "run_report.json", "{ not json");
  EXPECT_EQ(run().skipped, 3);
  EXPECT_FALSE(nlohmann::json::parse(read(out / "run_report.json"))["inputs"][0].contains("earlier"));
}

TEST_F(RunnerTest, ResumesAfterAnInterruption) {
  test::write_text(in / "a.txt", "a");
  test::write_text(in / "b.txt", "b");
  run();
  // As a killed run leaves it: b never finished, a half-written staging folder remains.
  fs::remove_all(out / "b");
  test::write_text(out / ".b.partial" / "copy.txt", "half");
  RunSummary s = run();
  EXPECT_EQ(s.skipped, 1);
  EXPECT_EQ(s.ok, 1);
  EXPECT_EQ(read(out / "b" / "copy.txt"), "b");
  EXPECT_FALSE(fs::exists(out / ".b.partial"));
}

TEST_F(RunnerTest, GoesOnPastABadInputAndLeavesNothingOfIt) {
  test::write_text(in / "1.txt", "good");
  test::write_text(in / "2.txt", "bad");
  test::write_text(in / "3.txt", "good");
  RunSummary s = run(false, 0, 1, /*threads=*/2);
  EXPECT_EQ(s.ok, 2);
  EXPECT_EQ(s.failed, 1);
  EXPECT_TRUE(fs::exists(out / "1" / "copy.txt"));
  EXPECT_TRUE(fs::exists(out / "3" / "copy.txt"));
  EXPECT_FALSE(fs::exists(out / "2"));  // not even the file written before the failure
  EXPECT_FALSE(fs::exists(out / ".2.partial"));
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  ASSERT_EQ(report["inputs"].size(), 3u);
  EXPECT_EQ(report["inputs"][1]["status"], "failed");
  EXPECT_EQ(report["inputs"][1]["error"], "test.read_text: " + (in / "2.txt").string() + ": marked bad");
  EXPECT_EQ(report["counts"]["ok"], 2);
  // A second run retries the failed one only.
  s = run();
  EXPECT_EQ(s.skipped, 2);
  EXPECT_EQ(s.failed, 1);
}

TEST_F(RunnerTest, BatchesGoThroughTheStagesTogetherAndFailAlone) {
  test::write_text(dir / "b.yaml",
                   "inputs: {include: ['*.txt']}\npipeline:\n  - stage: test.read_text\n  - stage: test.batch_sizes\n");
  const Pipeline batched = Pipeline::load(dir / "b.yaml");
  for (const char* name : {"1", "2", "3", "4", "5"}) test::write_text(in / (std::string(name) + ".txt"), "good");
  test::write_text(in / "2.txt", "bad");
  test::largest_batch = 0;
  const RunSummary s = run_folder(batched, options(3));
  EXPECT_EQ(s.ok, 4);
  EXPECT_EQ(s.failed, 1);
  // Inputs 1-3 form a batch, of which 2 fails in the first stage: the second
  // stage sees 1 and 3 together; then 4 and 5.
  EXPECT_EQ(test::largest_batch, 2);
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  EXPECT_EQ(report["batch"], 3);
  EXPECT_EQ(report["inputs"][1]["error"], "test.read_text: " + (in / "2.txt").string() + ": marked bad");
  EXPECT_FALSE(fs::exists(out / "2"));
  for (const char* name : {"1", "3", "4", "5"}) EXPECT_TRUE(fs::exists(out / name / "copy.txt")) << name;
}

TEST_F(RunnerTest, ABatchThatFailsWholeIsRetriedOneByOne) {
  test::write_text(
      dir / "w.yaml",
      "inputs: {include: ['*.txt']}\npipeline:\n  - stage: test.read_text\n  - stage: test.batch_fails_whole\n");
  const Pipeline whole = Pipeline::load(dir / "w.yaml");
  for (const char* name : {"1", "3", "4"}) test::write_text(in / (std::string(name) + ".txt"), "good");
  test::write_text(in / "2.txt", "poison");
  const RunSummary s = run_folder(whole, options(4));
  EXPECT_EQ(s.ok, 3);
  EXPECT_EQ(s.failed, 1);
  // Its own error, not the batch's; the framework names the input the stage did not.
  EXPECT_EQ(s.results[1].error, "test.batch_fails_whole: " + (in / "2.txt").string() + ": cannot take this packet");
  EXPECT_EQ(s.results[0].metadata.at("whole"), "alone");
  EXPECT_EQ(s.results[3].metadata.at("whole"), "alone");
}

TEST_F(RunnerTest, OutOfMemoryIsSaidInWordsWithTheInput) {
  test::write_text(dir / "m.yaml", "inputs: {include: ['*.txt']}\npipeline:\n  - stage: test.read_text\n");
  const Pipeline p = Pipeline::load(dir / "m.yaml");
  test::write_text(in / "1.txt", "good");
  test::write_text(in / "2.txt", "huge");
  for (int batch : {1, 2}) {
    RunOptions o = options(batch);
    o.overwrite = true;
    const RunSummary s = run_folder(p, o);
    EXPECT_EQ(s.ok, 1);
    ASSERT_EQ(s.results.size(), 2u);
    EXPECT_EQ(s.results[1].error, "test.read_text: " + (in / "2.txt").string() + ": ran out of memory") << batch;
  }
}

TEST_F(RunnerTest, ReportsAnUnreadableEntryAndGoesOn) {
  test::write_text(in / "a.txt", "a");
  fs::create_symlink("loop.txt", in / "loop.txt");  // a link to itself cannot be read, even by root
  RunSummary s = run();
  EXPECT_EQ(s.ok, 1);
  EXPECT_EQ(s.failed, 1);
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  EXPECT_EQ(report["inputs"][0]["error"],
            "cannot read " + (in / "loop.txt").string() + ": Too many levels of symbolic links");
}

TEST_F(RunnerTest, MissingInputIsAnError) {
  EXPECT_EQ(message_of<std::runtime_error>([&] { list_inputs(dir / "nowhere", InputSelection{}); }),
            "input " + (dir / "nowhere").string() + " does not exist");
}

TEST_F(RunnerTest, ShardsAreCompleteAndDisjoint) {
  std::vector<fs::path> all;
  for (int i = 0; i < 17; ++i) all.push_back(in / ("f" + std::to_string(100 + i) + ".txt"));
  for (int n : {1, 2, 3, 5, 17, 20}) {
    std::multiset<fs::path> seen;
    for (int i = 0; i < n; ++i)
      for (const auto& p : shard(all, i, n)) seen.insert(p);
    EXPECT_EQ(seen.size(), all.size()) << n;
    EXPECT_EQ(std::set<fs::path>(seen.begin(), seen.end()).size(), all.size()) << n;  // no input twice
  }
  EXPECT_EQ(shard(all, 1, 5), (std::vector<fs::path>{all[1], all[6], all[11], all[16]}));
  EXPECT_THROW(shard(all, 3, 3), std::invalid_argument);

  for (const auto& p : all) test::write_text(p, p.filename().string());
  EXPECT_EQ(run(false, 0, 3).ok, 6);
  EXPECT_EQ(run(false, 1, 3).ok, 6);
  EXPECT_EQ(run(false, 2, 3).ok, 5);
  for (const auto& p : all) EXPECT_TRUE(fs::exists(out / p.stem() / "copy.txt")) << p;
  EXPECT_TRUE(fs::exists(out / "run_report.shard-2-of-3.json"));
}

TEST_F(RunnerTest, ShardFromSlurm) {
  setenv("SLURM_ARRAY_TASK_ID", "12", 1);
  setenv("SLURM_ARRAY_TASK_MIN", "10", 1);
  setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  int index = -1, count = -1;
  EXPECT_TRUE(shard_from_slurm(index, count));
  EXPECT_EQ(index, 2);
  EXPECT_EQ(count, 4);
  unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_FALSE(shard_from_slurm(index, count));
}

TEST_F(RunnerTest, OutputFoldersKeepExtensionsOnlyWhenNeeded) {
  const auto folders = output_folders(in, {in / "a.ply", in / "a.obj", in / "s" / "b.ply"}, out);
  EXPECT_EQ(folders, (std::vector<fs::path>{out / "a_ply", out / "a_obj", out / "s" / "b"}));
}

TEST_F(RunnerTest, AFileBesideAFolderOfItsNameKeepsItsExtension) {
  const auto folders = output_folders(in, {in / "a.obj", in / "a" / "b.obj"}, out);
  EXPECT_EQ(folders, (std::vector<fs::path>{out / "a_obj", out / "a" / "b"}));
  // And the run publishes both: before, "a" held a.obj's results and a/b.obj was "skipped".
  test::write_text(in / "a.obj", "one");
  test::write_text(in / "a" / "b.obj", "two");
  test::write_text(dir / "objs.yaml", "inputs: {include: ['*.obj']}\npipeline:\n  - stage: test.read_text\n");
  pipeline = Pipeline::load(dir / "objs.yaml");
  EXPECT_EQ(run().ok, 2);
  EXPECT_EQ(read(out / "a_obj" / "copy.txt"), "one");
  EXPECT_EQ(read(out / "a" / "b" / "copy.txt"), "two");
}

TEST_F(RunnerTest, InputsThatStillShareAFolderAreRefusedBeforeAnythingRuns) {
  EXPECT_EQ(message_of<std::invalid_argument>([&] {
              output_folders(in, {in / "x.obj", in / "x.ply", in / "x_ply.obj"}, out);
            }),
            "inputs " + (in / "x.ply").string() + " and " + (in / "x_ply.obj").string() + " would both write to " +
                (out / "x_ply").string() + ": rename one of them");
}

TEST_F(RunnerTest, NamesMatchWhateverTheirCase) {
  test::write_text(in / "A.TXT", "upper");
  test::write_text(in / "b.txt", "lower");
  const InputList l = list_inputs(in, InputSelection{});
  EXPECT_EQ(l.files, (std::vector<fs::path>{in / "A.TXT", in / "b.txt"}));
}

TEST_F(RunnerTest, AFolderWithoutInputsSaysWhatItLookedForAndFound) {
  test::write_text(in / "notes.md", "n");
  test::write_text(in / "sub" / "more.md", "n");
  test::write_text(in / "scan.stl", "s");
  EXPECT_EQ(message_of<std::runtime_error>([&] {
              list_inputs(in, InputSelection{{"*.ply", "*.obj"}, {}});
            }),
            "no input files in " + in.string() + ": looked for *.ply, *.obj; found .md (2), .stl (1)");
}

TEST_F(RunnerTest, ANameThatIsNotUtf8StillGetsItsReport) {
  test::write_text(in / "caf\xe9.txt", "latin-1 name");
  test::write_text(in / "b.txt", "b");
  RunSummary s = run();
  EXPECT_EQ(s.ok, 2);
  EXPECT_EQ(read(out / "caf\xe9" / "copy.txt"), "latin-1 name");
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  EXPECT_EQ(report["inputs"][1]["input"], (in / "caf\xef\xbf\xbd.txt").string());
  EXPECT_EQ(report["counts"]["ok"], 2);
}

TEST_F(RunnerTest, FifosAreRefusedNotRead) {
  test::write_text(in / "a.txt", "a");
  ASSERT_EQ(::mkfifo((in / "pipe.txt").c_str(), 0644), 0);
  RunSummary s = run();  // reading it would wait forever
  EXPECT_EQ(s.ok, 1);
  EXPECT_EQ(s.failed, 1);
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  EXPECT_EQ(report["inputs"][0]["error"], (in / "pipe.txt").string() + " is a FIFO, not a file");
  EXPECT_EQ(message_of<std::runtime_error>([&] { list_inputs(in / "pipe.txt", InputSelection{}); }),
            "input " + (in / "pipe.txt").string() + " is a FIFO, not a file or a folder");
}

TEST_F(RunnerTest, AnOutputInsideTheInputIsRefused) {
  test::write_text(in / "a.txt", "a");
  out = in / "results";
  EXPECT_THROW(run(), std::invalid_argument);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(message_of<std::invalid_argument>([&] { check_output_outside_input(in / ".", in); }),
            "the output " + in.string() +
                " is the input folder: a later run would take the results for inputs. "
                "Choose an output folder outside it");
  EXPECT_NO_THROW(check_output_outside_input(in, dir / "in_results"));  // a sibling whose name starts alike
  EXPECT_NO_THROW(check_output_outside_input(in / "a.txt", in));        // one file: its outputs are no inputs
}

// Holds the lock file of an output folder as another process's run would.
struct HeldLock {
  int fd;
  HeldLock(const fs::path& file, int how) : fd(::open(file.c_str(), O_RDWR | O_CREAT, 0644)) {
    EXPECT_EQ(::flock(fd, how | LOCK_NB), 0);
    EXPECT_EQ(::write(fd, "4242\n", 5), 5);
  }
  ~HeldLock() { ::close(fd); }
};

TEST_F(RunnerTest, ASecondRunOnTheSameOutputFailsAtOnceNamingTheFirst) {
  test::write_text(in / "a.txt", "a");
  fs::create_directories(out);
  {
    const HeldLock other(out / ".lock", LOCK_EX);
    EXPECT_EQ(message_of<std::runtime_error>([&] { run(); }),
              "the output folder " + out.string() +
                  " is in use by another run (process 4242): wait for it to finish, or choose another --output");
    EXPECT_FALSE(fs::exists(out / "a"));
  }
  EXPECT_EQ(run().ok, 1);                   // the lock goes with its holder
  EXPECT_FALSE(fs::exists(out / ".lock"));  // and a run that ends removes its file: two runs, the same files
}

TEST_F(RunnerTest, ShardsShareTheOutputButNotAShard) {
  for (const char* n : {"a.txt", "b.txt"}) test::write_text(in / n, n);
  fs::create_directories(out);
  {
    const HeldLock shard_one(out / ".lock.shard-1-of-2", LOCK_EX), folder(out / ".lock", LOCK_SH);
    EXPECT_EQ(run(false, 0, 2).ok, 1);  // another shard running beside it is fine
    EXPECT_FALSE(fs::exists(out / ".lock.shard-0-of-2"));
    EXPECT_TRUE(fs::exists(out / ".lock"));  // still held by the other shard
    EXPECT_THROW(run(false, 1, 2), std::runtime_error);
  }
  const HeldLock whole(out / ".lock", LOCK_EX);  // an unsharded run excludes every shard
  EXPECT_THROW(run(false, 1, 2), std::runtime_error);
}

// A run in 3 shards merges into the report a single run writes: the same
// inputs in the same order with the same statuses, the counts summed.
TEST_F(RunnerTest, ShardReportsMergeIntoTheReportOfOneRun) {
  for (const char* n : {"a.txt", "b.txt", "c.txt", "d.txt", "e.txt"}) test::write_text(in / n, "good");
  test::write_text(in / "f.txt", "bad");
  fs::create_directories(out);
  EXPECT_EQ(message_of<std::invalid_argument>([&] { merge_shard_reports(out); }),
            "no shard reports (run_report.shard-I-of-N.json) in " + out.string());
  run(false, 0, 3);
  run(false, 2, 3);
  EXPECT_EQ(message_of<std::invalid_argument>([&] { merge_shard_reports(out); }),
            "shard 1 of 3 in " + out.string() + " wrote no report yet (still running, or stopped before it could?)");
  run(false, 1, 3);
  const MergedReport m = merge_shard_reports(out);
  EXPECT_EQ(m.shards, 3);
  EXPECT_EQ(m.ok, 5);
  EXPECT_EQ(m.failed, 1);
  const auto merged = nlohmann::json::parse(read(out / "run_report.json"));
  const fs::path single_out = dir / "single";
  RunOptions o = options();
  o.output = single_out;
  run_folder(pipeline, o);
  const auto single = nlohmann::json::parse(read(single_out / "run_report.json"));
  ASSERT_EQ(merged["inputs"].size(), single["inputs"].size());
  for (size_t i = 0; i < single["inputs"].size(); ++i) {
    EXPECT_EQ(merged["inputs"][i]["input"], single["inputs"][i]["input"]);
    EXPECT_EQ(merged["inputs"][i]["status"], single["inputs"][i]["status"]);
    EXPECT_EQ(fs::path(merged["inputs"][i]["output"].get<std::string>()).lexically_relative(out),
              fs::path(single["inputs"][i]["output"].get<std::string>()).lexically_relative(single_out));
  }
  EXPECT_EQ(merged["counts"], single["counts"]);
  EXPECT_EQ(merged["merged_from"].size(), 3u);
  // A shard report of another run beside them is refused, not mixed in.
  test::write_text(out / "run_report.shard-0-of-2.json", "{}");
  EXPECT_NE(message_of<std::invalid_argument>([&] { merge_shard_reports(out); }).find(": remove those of the older run"),
            std::string::npos);
}

TEST_F(RunnerTest, AStopSignalFinishesTheInputInFlightAndReportsTheRest) {
  test::write_text(in / "1.txt", "one");
  test::write_text(in / "2.txt", "interrupt");  // SIGINT while this input runs
  test::write_text(in / "3.txt", "three");
  test::write_text(in / "4.txt", "four");
  install_stop_handlers();
  RunSummary s = run();
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(s.ok, 2);
  EXPECT_EQ(s.not_run, 2);
  EXPECT_EQ(s.failed, 0);
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  EXPECT_EQ(report["inputs"][2]["status"], "not run");
  EXPECT_EQ(report["counts"]["not_run"], 2);
  EXPECT_EQ(report["interrupted"], true);
  EXPECT_FALSE(fs::exists(out / "3"));
  // The handler was for one signal only; the next run, with a new one, does the rest.
  struct sigaction now {};
  ::sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
  install_stop_handlers();
  test::write_text(in / "2.txt", "two");
  s = run();
  EXPECT_EQ(s.ok, 2);
  EXPECT_EQ(s.skipped, 2);
  EXPECT_EQ(read(out / "4" / "copy.txt"), "four");
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace nt
