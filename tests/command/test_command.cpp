// SPDX-License-Identifier: BSD-3-Clause
// The neuraltailor command end to end on tests/data/.
#include "../pipeline/fake_stages.hpp"
#include "garment/mesh_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <regex>
#include <set>
#include <sstream>
#include <cstdio>
#include <fstream>

namespace fs = std::filesystem;

namespace {

const fs::path data = NT_TEST_DATA_DIR;

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

// `env`: variable assignments for the command ("A=1 B=2").
Result nt_command(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(NT_EXECUTABLE) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string read(const fs::path& f) {
  std::ifstream s(f);
  return std::string(std::istreambuf_iterator<char>(s), {});
}

// The vertex count a PLY header declares.
int ply_points(const fs::path& f) {
  const std::string text = read(f);
  const auto at = text.find("element vertex ");
  return at == std::string::npos ? -1 : std::stoi(text.substr(at + 15));
}

TEST(Command, VersionAndHelp) {
  Result v = nt_command("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.output, "neuraltailor " NT_VERSION_TEXT " (plugin ABI 4)\n");
  Result h = nt_command("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.output.find("neuraltailor run CONFIG --input DIR|FILE --output DIR"), std::string::npos);
  // --help after a command: that command's part of the usage, nothing else.
  Result run = nt_command("run configs/neuraltailor.yaml --help");
  EXPECT_EQ(run.code, 0);
  EXPECT_EQ(run.output.rfind("usage:\n  neuraltailor run CONFIG --input DIR|FILE --output DIR [options]\n", 0), 0u)
      << run.output;
  EXPECT_NE(run.output.find("--shard I/N"), std::string::npos);
  EXPECT_EQ(run.output.find("neuraltailor validate"), std::string::npos) << run.output;
  Result stages = nt_command("stages -h");
  EXPECT_EQ(stages.output.rfind("usage:\n  neuraltailor stages [--verbose]\n", 0), 0u) << stages.output;
  EXPECT_EQ(stages.output.find("neuraltailor synth"), std::string::npos) << stages.output;
  EXPECT_EQ(nt_command("frobnicate --help").code, 2);
  Result bad = nt_command("frobnicate");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.output, "neuraltailor: unknown command \"frobnicate\"\n(neuraltailor --help for usage)\n");
}

// OpenMP reads its wait policy once, while it loads: the command sets the
// passive one before that (GOMP_SPINCOUNT 0 where the default spins 300,000
// times), keeps a policy the user chose, and starts torch once.
TEST(Command, OpenMpWaitsPassivelyUnlessTheUserChose) {
  const Result chosen_by_us = nt_command("--version", "env -u OMP_WAIT_POLICY OMP_DISPLAY_ENV=verbose");
  ASSERT_EQ(chosen_by_us.code, 0) << chosen_by_us.output;
  if (chosen_by_us.output.find("GOMP_SPINCOUNT") == std::string::npos)
    GTEST_SKIP() << "this build loads no OpenMP (built without the nn library)";
  EXPECT_NE(chosen_by_us.output.find("GOMP_SPINCOUNT = '0'"), std::string::npos) << chosen_by_us.output;
  const std::string begin = "OPENMP DISPLAY ENVIRONMENT BEGIN";
  const auto first = chosen_by_us.output.find(begin);
  EXPECT_EQ(chosen_by_us.output.find(begin, first + 1), std::string::npos) << "OpenMP loaded twice:\n"
                                                                           << chosen_by_us.output;
  const Result chosen_by_user = nt_command("--version", "OMP_WAIT_POLICY=active OMP_DISPLAY_ENV=verbose");
  EXPECT_NE(chosen_by_user.output.find("OMP_WAIT_POLICY = 'ACTIVE'"), std::string::npos) << chosen_by_user.output;
}

// The launcher alone, without the program beside it, says what it could not start.
TEST(Command, TheLauncherNamesTheProgramItCannotStart) {
  const fs::path dir = nt::test::temp_dir("launcher_alone");
  fs::copy_file(NT_EXECUTABLE, dir / "neuraltailor", fs::copy_options::overwrite_existing);
  const int status = std::system(((dir / "neuraltailor").string() + " --version > " + (dir / "out.txt").string() +
                                  " 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 127);
  EXPECT_EQ(read(dir / "out.txt"), "neuraltailor: cannot start " + (dir / "neuraltailor-main").string() +
                                       ": No such file or directory\n");
}

// Two example scans written as one OBJ, a tee over trousers: the outfit
// models (configs/neuraltailor_outfits.yaml, and
// configs/neuraltailor_parts_outfits.yaml, which learned from outfits too)
// read both garments; the default model alone drops the tee's sleeves
// (models/neuraltailor_outfits/CARD.md), but the default pipeline keeps the
// second opinion's pattern, which sews once the tee's front and back hems
// are split and sewn to the trousers' waist halves (nn.classify_stitches
// split_edges): all of both garments' classes.
TEST(Command, TheOutfitModelReadsATeeOverTrousers) {
  const fs::path root = fs::path(NT_TEST_DATA_DIR) / ".." / "..";
  if (nt_command("stages").output.find("nn.encode") == std::string::npos)
    GTEST_SKIP() << "built without the nn library";
  const fs::path dir = nt::test::temp_dir("outfit_scan");
  fs::create_directories(dir / "in");
  // The two scans as one mesh: the trousers' vertices after the tee's.
  nt::TriangleMesh outfit;
  for (const char* scan : {"examples/tee/tee_scan.obj", "examples/pants_straight_sides/pants_straight_sides_scan.obj"}) {
    const nt::TriangleMesh mesh = nt::read_obj(root / scan);
    const Eigen::Index v = outfit.vertices.rows(), f = outfit.faces.rows();
    outfit.vertices.conservativeResize(v + mesh.vertices.rows(), 3);
    outfit.vertices.bottomRows(mesh.vertices.rows()) = mesh.vertices;
    outfit.faces.conservativeResize(f + mesh.faces.rows(), 3);
    outfit.faces.bottomRows(mesh.faces.rows()) = mesh.faces.array() + int(v);
  }
  nt::write_obj(outfit, dir / "in" / "tee_over_trousers.obj");
  auto classes = [&](const std::string& config) {
    const fs::path out = dir / config;
    const Result r = nt_command("run " + (root / "configs" / (config + ".yaml")).string() + " --input " +
                                (dir / "in").string() + " --output " + out.string() + " --quiet");
    EXPECT_EQ(r.code, 0) << r.output;
    std::set<std::string> found;
    std::ifstream file(out / "tee_over_trousers" / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(file);
    for (const auto& panel : summary.at("panels")) found.insert(panel.at("class"));
    return found;
  };
  const std::set<std::string> sleeves{"sleeve_lb", "sleeve_lf", "sleeve_rb", "sleeve_rf"};
  const std::set<std::string> trousers{"pant_back_left", "pant_back_right", "pant_front_left", "pant_front_right"};
  std::set<std::string> both{"top_back", "top_front"};
  both.insert(sleeves.begin(), sleeves.end());
  both.insert(trousers.begin(), trousers.end());
  EXPECT_EQ(classes("neuraltailor_outfits"), both);
  EXPECT_EQ(classes("neuraltailor_parts_outfits"), both);
  const std::set<std::string> alone = classes("neuraltailor_fast");
  for (const auto& c : trousers) EXPECT_TRUE(alone.count(c)) << c;
  for (const auto& c : sleeves) EXPECT_FALSE(alone.count(c)) << c;
  EXPECT_EQ(classes("neuraltailor"), both);
}

TEST(Command, StagesVerboseListsEveryOption) {
  Result r = nt_command("stages --verbose");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("noise.gaussian           Add Gaussian noise"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("    sigma            double          default 0  [0, 100]\n"
                          "        Standard deviation of the noise added to each coordinate, cm"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("    method           choice          default \"auto\"  one of: auto, area, random, fps"),
            std::string::npos);
  Result plain = nt_command("stages");
  EXPECT_EQ(plain.output.find("default"), std::string::npos);
}

TEST(Command, ValidateReportsTheFirstMistake) {
  EXPECT_EQ(nt_command("validate " + (data / "configs/points.yaml").string()).output,
            (data / "configs/points.yaml").string() +
                ": valid, 4 stages: io.load_scan pcl.resample noise.gaussian io.write_cloud\n");
  const auto dir = nt::test::temp_dir("cmd");
  nt::test::write_text(dir / "bad.yaml",
                       "pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n    with: {points: many}\n");
  Result r = nt_command("validate " + (dir / "bad.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output, (dir / "bad.yaml").string() +
                          ":4:20: stage 'pcl.resample', option 'points': expected a whole number, got \"many\"\n");
  nt::test::write_text(dir / "broken.yaml", "pipeline:\n  - stage: [io.load_scan\n");
  r = nt_command("validate " + (dir / "broken.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output.substr(0, (dir / "broken.yaml").string().size() + 25),
            (dir / "broken.yaml").string() + ":3:1: YAML syntax error: ");
}

TEST(Command, ValidateRefusesNnStagesOfTwoModels) {
  if (nt_command("stages").output.find("nn.encode") == std::string::npos)
    GTEST_SKIP() << "built without the networks (NEURALTAILOR_WITH_TORCH=OFF)";
  const fs::path root = data.parent_path().parent_path();
  const std::string config = (root / "configs/neuraltailor.yaml").string();
  // This test failed twice in full parallel runs of the suite and never alone:
  // the outputs say why, should it again.
  const Result same = nt_command("validate " + config);
  EXPECT_EQ(same.code, 0) << same.output;
  // The panels of one model read from the codes of another validate and run
  // "ok" with meaningless patterns: refused before anything runs.
  const Result r =
      nt_command("validate " + config + " --set nn.decode_panels.model=" + (root / "models/lstm_baseline").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("stage 'nn.decode_panels', option 'model': \"" + (root / "models/lstm_baseline").string() +
                          "\" differs from \""),
            std::string::npos)
      << r.output;
  // The line of the stage that gave the first model, wherever the config's comments put it.
  int encode_line = 0;
  {
    std::ifstream in(config);
    std::string text;
    for (int n = 1; std::getline(in, text); ++n)
      if (text.find("- stage: nn.encode") != std::string::npos) {
        encode_line = n;
        break;
      }
  }
  ASSERT_GT(encode_line, 0);
  EXPECT_NE(r.output.find("given to pipeline[4] nn.encode (line " + std::to_string(encode_line) +
                          "): the stages of one pipeline must share one 'model'"),
            std::string::npos)
      << r.output;
}

// A synth plan validates as `synth` runs it (its packets carry a garment type
// and seed); the same stages in a plan without a dataset cannot get one.
TEST(Command, ValidateKnowsWhatOnlySynthGives) {
  if (nt_command("stages").output.find("synth.sample_design") == std::string::npos)
    GTEST_SKIP() << "built without the simulator (NEURALTAILOR_WITH_SYNTH=OFF)";
  const fs::path root = data.parent_path().parent_path();
  const Result plan = nt_command("validate " + (root / "configs/synth/fresh_test.yaml").string());
  EXPECT_EQ(plan.code, 0) << plan.output;
  EXPECT_NE(plan.output.find("valid, 3 stages: synth.sample_design synth.drape synth.write_sample"), std::string::npos)
      << plan.output;
  const fs::path dir = fs::temp_directory_path() / "nt_validate_design";
  fs::create_directories(dir);
  std::ofstream(dir / "run.yaml") << "pipeline:\n  - stage: synth.sample_design\n    with: {types: "
                                  << (root / "configs/synth/types").string() << "}\n";
  const Result r = nt_command("validate " + (dir / "run.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("run.yaml:2:12: stage 'synth.sample_design': needs design (a garment type and seed, from "
                          "`neuraltailor synth`), which no earlier stage provides"),
            std::string::npos)
      << r.output;
}

// The fit check's result is said where a user looks: the input's console
// line, summary.json and run_report.json.
TEST(Command, TheFitCheckIsOnTheConsoleLineAndInTheSummaries) {
  const auto out = nt::test::temp_dir("refit") / "out";
  const fs::path root = fs::path(NT_TEST_DATA_DIR) / ".." / "..";
  const Result r = nt_command("run " + (root / "configs/neuraltailor_refit.yaml").string() + " --input " +
                              (root / "examples/tee").string() + " --output " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::regex line(R"(\[1/1\] ok tee_scan\.obj \([0-9.]+ s\): refit: sewn, ([0-9.]+) cm from the input \(Chamfer\))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, line)) << r.output;
  const auto summary = nlohmann::json::parse(read(out / "tee_scan" / "summary.json"));
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  const double chamfer = summary["metrics"]["refit.chamfer_cm"].get<double>();
  EXPECT_EQ(report["inputs"][0]["metrics"]["refit.chamfer_cm"].get<double>(), chamfer);
  EXPECT_NEAR(std::stod(m[1]), chamfer, 0.05);
  EXPECT_LT(chamfer, 5.0);
  EXPECT_EQ(summary["metrics"]["refit.sewn"].get<double>(), 1.0);
}

// The second opinion of configs/neuraltailor.yaml: an eight-panel skirt
// of a seed training never used, whose default-model pattern is too wide at
// the waist and falls off the body, is written as the parts-and-outfits
// model predicts it, which sews.
TEST(Command, APatternThatCannotBeSewnIsPredictedAgainByTheNextModel) {
  const auto out = nt::test::temp_dir("fallback") / "out";
  const fs::path root = fs::path(NT_TEST_DATA_DIR) / ".." / "..";
  const Result r = nt_command("run " + (root / "configs/neuraltailor.yaml").string() + " --input " +
                              (data / "fallback").string() + " --output " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("[1/1] ok skirt_8_panels_sim.obj"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fallback: the first pattern could not be sewn; neuraltailor_parts_outfits.yaml's sews; "
                          "refit: sewn, "),
            std::string::npos)
      << r.output;
  const auto summary = nlohmann::json::parse(read(out / "skirt_8_panels_sim" / "summary.json"));
  EXPECT_EQ(fs::path(summary["metadata"]["fallback"].get<std::string>()).filename(), "neuraltailor_parts_outfits.yaml");
  EXPECT_EQ(summary["metrics"]["refit.sewn"].get<double>(), 1.0);
  EXPECT_LT(summary["metrics"]["refit.chamfer_cm"].get<double>(), 4.0);
  EXPECT_FALSE(summary.contains("warnings")) << summary.dump();  // the unsewn pattern's warning went with it
  const auto spec = nlohmann::json::parse(read(out / "skirt_8_panels_sim" / "specification.json"));
  EXPECT_EQ(spec["pattern"]["panels"].size(), 8u);
}

TEST(Command, RunsTheFolderAndResumes) {
  const auto out = nt::test::temp_dir("cmd") / "out";
  const std::string args = "run " + (data / "configs/points.yaml").string() + " --input " + (data / "scans").string() +
                           " --output " + out.string();
  Result r = nt_command(args + " --threads 2");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* f : {"tube_mesh", "tube_points_pcd", "tube_points_xyz", "skirt_sample/skirt_sample_sim"})
    EXPECT_EQ(ply_points(out / f / "points.ply"), 100) << f;
  EXPECT_NE(r.output.find("4 ok, 0 skipped, 0 failed"), std::string::npos) << r.output;
  auto report = nlohmann::json::parse(read(out / "run_report.json"));
  EXPECT_EQ(report["inputs"].size(), 4u);

  r = nt_command(args);
  EXPECT_NE(r.output.find("0 ok, 4 skipped, 0 failed"), std::string::npos) << r.output;
  r = nt_command(args + " --overwrite --set pcl.resample.points=42");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(ply_points(out / "tube_mesh" / "points.ply"), 42);
}

TEST(Command, BadInputsAreReportedAndTheRestGoesOn) {
  const auto dir = nt::test::temp_dir("cmd");
  const fs::path in = dir / "in", out = dir / "out";
  fs::create_directories(in);
  for (const char* f : {"empty.ply", "nan.xyz", "truncated.ply", "no_faces.obj"}) fs::copy(data / "bad" / f, in / f);
  fs::copy(data / "scans/tube_mesh.ply", in / "good.ply");
  nt::test::write_text(dir / "c.yaml",
                       "pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n"
                       "    with: {points: 50, method: area}\n  - stage: io.write_cloud\n");
  Result r = nt_command("run " + (dir / "c.yaml").string() + " --input " + in.string() + " --output " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("1 ok, 0 skipped, 4 failed"), std::string::npos) << r.output;
  EXPECT_EQ(ply_points(out / "good" / "points.ply"), 50);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(out)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"good", "run_report.json"}));  // nothing of the failures, nor the lock
  const auto report = nlohmann::json::parse(read(out / "run_report.json"));
  std::map<std::string, std::string> error;
  for (const auto& i : report["inputs"])
    error[fs::path(i["input"].get<std::string>()).filename().string()] = i.value("error", "");
  EXPECT_EQ(error["empty.ply"], "io.load_scan: " + (in / "empty.ply").string() + ": file is empty");
  EXPECT_EQ(error["nan.xyz"],
            "io.load_scan: " + (in / "nan.xyz").string() + ": point 1 has a non-finite coordinate (4, nan, 6)");
  EXPECT_NE(error["truncated.ply"].find("truncated"), std::string::npos) << error["truncated.ply"];
  EXPECT_EQ(error["no_faces.obj"],
            "pcl.resample: " + (in / "no_faces.obj").string() +
                ": mesh has no faces; area sampling needs triangles (use method: random or fps)");
}

TEST(Command, UnreadableFolderIsReportedAndTheRestGoesOn) {
  // Root reads every folder, so the command runs as an unprivileged user here.
  const std::string as_user = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  if (!as_user.empty() &&
      std::system((as_user + "test -x " NT_EXECUTABLE " -a -r " + (data / "configs/points.yaml").string()).c_str()) !=
          0)
    GTEST_SKIP() << "the unprivileged user cannot reach the build or test data folders";
  const auto dir = nt::test::temp_dir("cmd");
  const fs::path in = dir / "in", out = dir / "out";
  fs::create_directories(in / "locked");
  fs::copy(data / "scans/tube_mesh.ply", in / "good.ply");
  fs::copy(data / "scans/tube_mesh.ply", in / "locked" / "hidden.ply");
  fs::permissions(dir, fs::perms::all);
  fs::permissions(in / "locked", fs::perms::none);
  const std::string cmd = as_user + NT_EXECUTABLE + " run " + (data / "configs/points.yaml").string() + " --input " +
                          in.string() + " --output " + out.string() + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string output;
  std::array<char, 4096> buf{};
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), pipe)) > 0;) output.append(buf.data(), n);
  const int status = pclose(pipe);
  fs::permissions(in / "locked", fs::perms::owner_all);
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_NE(output.find("cannot read folder " + (in / "locked").string() + ": Permission denied"), std::string::npos)
      << output;
  EXPECT_EQ(ply_points(out / "good" / "points.ply"), 100);
  EXPECT_NE(output.find("1 ok, 0 skipped, 1 failed"), std::string::npos) << output;
}

TEST(Command, UnknownExtensionGivenAsAFile) {
  const auto out = nt::test::temp_dir("cmd") / "out";
  Result r = nt_command("run " + (data / "configs/points.yaml").string() + " --input " +
                        (data / "bad/unknown.fbx").string() + " --output " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find((data / "bad/unknown.fbx").string() + ": unknown extension '.fbx'"), std::string::npos)
      << r.output;
}

TEST(Command, ShardsSplitTheInputs) {
  const auto out = nt::test::temp_dir("cmd") / "out";
  const std::string args = "run " + (data / "configs/points.yaml").string() + " --input " + (data / "scans").string() +
                           " --output " + out.string();
  EXPECT_EQ(nt_command(args + " --shard 0/2").code, 0);
  EXPECT_EQ(nt_command(args + " --shard 1/2").code, 0);
  const auto a = nlohmann::json::parse(read(out / "run_report.shard-0-of-2.json"));
  const auto b = nlohmann::json::parse(read(out / "run_report.shard-1-of-2.json"));
  EXPECT_EQ(a["counts"]["ok"].get<int>() + b["counts"]["ok"].get<int>(), 4);
  Result r = nt_command(args + " --shard 2/2");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output,
            "neuraltailor run: --shard expects I/N with 0 <= I < N, got \"2/2\"\n(neuraltailor run --help for its "
            "options)\n");
  // Slurm's array variables give the shard when --shard is not there, and are
  // checked the same way.
  r = nt_command(args, "SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("neuraltailor run: Slurm's array variables give shard 4/4, which is not valid (0 <= I < N)"),
            std::string::npos)
      << r.output;
}

// A command's own section of its config (dataset:, train:) is read as a
// stage's options are: the same errors, named after the section.
TEST(Command, SectionsOfACommandsConfigReportLikeStages) {
  const std::string stages = nt_command("stages").output;
  const fs::path dir = nt::test::temp_dir("sections");
  const fs::path types = data.parent_path().parent_path() / "configs/synth/types";
  if (stages.find("synth.sample_design") != std::string::npos) {
    nt::test::write_text(dir / "plan.yaml", "dataset:\n  sed: 3\n  types: " + types.string() +
                                                "\npipeline:\n  - stage: synth.sample_design\n    with: {types: " +
                                                types.string() + "}\n");
    Result r = nt_command("synth " + (dir / "plan.yaml").string() + " --output " + (dir / "out").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.output,
              (dir / "plan.yaml").string() + ":2:3: dataset: unknown option \"sed\"; did you mean \"seed\"?\n");
    nt::test::write_text(dir / "split.yaml", "dataset:\n  types: " + types.string() +
                                                 "\n  seen_split: {train: 3, test: -1}\npipeline: []\n");
    r = nt_command("synth " + (dir / "split.yaml").string() + " --output " + (dir / "out").string());
    EXPECT_EQ(r.output, (dir / "split.yaml").string() +
                            ":3:32: dataset.seen_split.test: value -1 is out of range, expected >= 0\n");
  }
  if (stages.find("nn.encode") != std::string::npos) {
    nt::test::write_text(dir / "train.yaml", "train:\n  data: x\n  epoch: 3\n");
    const Result r = nt_command("train " + (dir / "train.yaml").string() + " --output " + (dir / "model").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.output,
              (dir / "train.yaml").string() + ":3:3: train: unknown option \"epoch\"; did you mean \"epochs\"?\n");
  }
}

// Each command takes its own options: one that belongs to another command, or
// a second CONFIG, is an error naming the command, not something ignored.
TEST(Command, OptionsOfAnotherCommandAreRefused) {
  const std::string config = (data / "configs/points.yaml").string();
  Result r = nt_command("run " + config + " --input in --output out --noise 0.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output.rfind("neuraltailor run: unknown option --noise (run takes --input, --output, --threads, ", 0), 0u)
      << r.output;
  r = nt_command("validate " + config + " " + config);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output, "neuraltailor validate: unexpected argument \"" + config +
                          "\"\n(neuraltailor validate --help for its options)\n");
  r = nt_command("run " + config + " --input in --output out --threads 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output.rfind("neuraltailor run: --threads: Value 0 not in range 1 to 256\n", 0), 0u) << r.output;
  r = nt_command("run " + config + " --input in");
  EXPECT_EQ(r.output.rfind("neuraltailor run: --output is required\n", 0), 0u) << r.output;
  // --set takes one override each time: what follows is the command's again.
  r = nt_command("validate --set a.b=1 " + config);
  EXPECT_EQ(r.output.find("unexpected argument"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no stage \"a\""), std::string::npos) << r.output;
}

}  // namespace
