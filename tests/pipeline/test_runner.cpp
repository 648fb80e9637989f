// The folder runner: skip and resume, going on past a bad input, shards.
#include "fake_stages.hpp"

#include "pipeline/pipeline.hpp"
#include "pipeline/runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

  RunSummary run(bool overwrite = false, int index = 0, int count = 1, int threads = 1) {
    RunOptions o;
    o.input = in;
    o.output = out;
    o.overwrite = overwrite;
    o.shard_index = index;
    o.shard_count = count;
    o.threads = threads;
    o.progress = RunOptions::Progress::Quiet;
    return run_folder(pipeline, o);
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
  RunOptions o;
  o.input = in;
  o.output = out;
  o.batch = 3;
  o.progress = RunOptions::Progress::Quiet;
  test::largest_batch = 0;
  const RunSummary s = run_folder(batched, o);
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

TEST_F(RunnerTest, ReportsAnUnreadableEntryAndGoesOn) {
  test::write_text(in / "a.txt", "a");
  fs::create_symlink("loop.txt", in / "loop.txt");  // a link to itself cannot be read, even by root
  RunSummary s = run();
  EXPECT_EQ(s.ok, 1);
  EXPECT_EQ(s.failed, 1);
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  EXPECT_EQ(report["inputs"][0]["error"], "cannot read " + (in / "loop.txt").string() + ": Too many levels of symbolic links");
}

TEST_F(RunnerTest, MissingInputIsAnError) {
  try {
    list_inputs(dir / "nowhere", InputSelection{});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "input " + (dir / "nowhere").string() + " does not exist");
  }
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

}  // namespace
}  // namespace nt
