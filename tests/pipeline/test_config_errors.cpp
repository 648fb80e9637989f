// SPDX-License-Identifier: BSD-3-Clause
// Each mistake a user can make in a pipeline file, with the exact message and
// position it must be reported at.
#include "fake_stages.hpp"

#include "pipeline/errors.hpp"
#include "pipeline/pipeline.hpp"

#include <gtest/gtest.h>

namespace nt {
namespace {

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {},
                     std::string* file_out = nullptr) {
  const auto dir = test::temp_dir("config");
  const auto file = test::write_text(dir / "c.yaml", yaml);
  if (file_out) *file_out = file.string();
  try {
    Pipeline::load(file, overrides);
  } catch (const ConfigError& e) {
    return std::string(e.what()).substr(file.string().size());  // position and message, without the folder
  }
  return "no error";
}

TEST(ConfigErrors, YamlSyntax) {
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.model\n    with: {scale: 0.5\n"),
            ":4:1: YAML syntax error: end of map flow not found");
}

TEST(ConfigErrors, AnAliasCycleIsRefusedWhereItStarts) {
  EXPECT_EQ(error_of("x: &a [*a]\n"), ":1:4: an alias refers to a value that contains it (a cycle)");
}

TEST(ConfigErrors, AnAliasBombIsRefusedBeforeItExpands) {
  // Nine levels of nine aliases: 9^9 = 387 million values from ten lines.
  std::string yaml = "a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    yaml += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + p;
    for (int k = 1; k < 9; ++k) yaml += ", " + p;
    yaml += "]\n";
  }
  const std::string e = error_of(yaml);
  EXPECT_NE(e.find("the file expands to more than 100000 values (aliases repeating aliases?)"), std::string::npos) << e;
}

TEST(ConfigErrors, DeepNestingIsRefused) {
  const std::string yaml = "x: " + std::string(100, '[') + std::string(100, ']') + "\n";
  const std::string e = error_of(yaml);
  EXPECT_NE(e.find("values nest more than 64 levels deep"), std::string::npos) << e;
}

TEST(ConfigErrors, UnknownStageListsRegistered) {
  const std::string e = error_of("pipeline:\n  - stage: test.modle\n");
  EXPECT_EQ(e.substr(0, 53), ":2:12: unknown stage \"test.modle\" (did you mean \"test");
  EXPECT_NE(e.find("\"test.model\"?); registered stages: "), std::string::npos) << e;
  EXPECT_NE(e.find("io.load_scan"), std::string::npos) << e;
  EXPECT_NE(e.find("noise.gaussian"), std::string::npos) << e;
}

TEST(ConfigErrors, UnknownOptionSuggestsNearest) {
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {scael: 0.5}\n"),
            ":4:12: stage 'test.model': unknown option \"scael\"; did you mean \"scale\"?");
}

TEST(ConfigErrors, UnknownOptionFarFromAnyListsAll) {
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n    with:\n      colour: red\n"),
            ":4:7: stage 'test.read_text': unknown option \"colour\"; known options: output");
}

TEST(ConfigErrors, WrongType) {
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with:\n      count: 2.5\n"),
            ":5:14: stage 'test.model', option 'count': expected a whole number, got \"2.5\"");
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {scale: abc}\n"),
            ":4:19: stage 'test.model', option 'scale': expected a number, got \"abc\"");
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {flag: maybe}\n"),
            ":4:18: stage 'test.model', option 'flag': expected true or false, got \"maybe\"");
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {scale: [1, 2]}\n"),
            ":4:19: stage 'test.model', option 'scale': expected a number, got a list");
}

TEST(ConfigErrors, OutOfBounds) {
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {scale: 2}\n"),
            ":4:19: stage 'test.model', option 'scale': value 2 is out of range, expected [0, 1]");
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {count: 0}\n"),
            ":4:19: stage 'test.model', option 'count': value 0 is out of range, expected >= 1");
}

TEST(ConfigErrors, BadChoice) {
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {mode: fsat}\n"),
            ":4:18: stage 'test.model', option 'mode': unknown value \"fsat\", expected one of: fast, exact "
            "(did you mean \"fast\"?)");
}

TEST(ConfigErrors, MissingModelPath) {
  std::string file;
  const std::string e = error_of(
      "pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {model: nowhere/model}\n", {}, &file);
  const std::string dir = std::filesystem::path(file).parent_path().string();
  EXPECT_EQ(e, ":4:19: stage 'test.model', option 'model': path \"" + dir + "/nowhere/model\" does not exist");
}

TEST(ConfigErrors, StagesThatShareAModelMustNameOneFolder) {
  const auto dir = test::temp_dir("agree");
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  const std::string two_stages =
      "pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {model: " + (dir / "a").string() +
      "}\n  - stage: test.model\n    id: second\n    with: {model: ";
  EXPECT_EQ(error_of(two_stages + (dir / "b").string() + "}\n"),
            ":5:12: stage 'test.model', option 'model': \"" + (dir / "b").string() + "\" differs from \"" +
                (dir / "a").string() +
                "\" given to pipeline[2] test.model (line 3): the stages of one pipeline "
                "must share one 'model'");
  // The same folder spelled another way is the same model.
  EXPECT_EQ(error_of(two_stages + (dir / "b" / ".." / "a" / "").string() + "}\n"), "no error");
  // An override is checked as well.
  EXPECT_NE(error_of(two_stages + (dir / "a").string() + "}\n", {"second.model=" + (dir / "b").string()}), "no error");
}

TEST(ConfigErrors, ListLength) {
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.model\n    with: {box: [1, 2]}\n"),
            ":4:17: stage 'test.model', option 'box': expected a list of 3 values, got 2");
}

TEST(ConfigErrors, UnknownTopLevelKey) {
  EXPECT_EQ(error_of("pipelines:\n  - stage: test.read_text\n"),
            ":1:1: unknown key \"pipelines\" in the top level; did you mean \"pipeline\"?");
}

TEST(ConfigErrors, CommandsMayAllowTheirOwnTopLevelKeys) {
  std::string file;
  EXPECT_EQ(error_of("dataset: {seed: 1}\npipeline:\n  - stage: test.read_text\n", {}, &file),
            ":1:1: unknown key \"dataset\" in the top level; expected one of: plugins, inputs, pipeline");
  EXPECT_EQ(Pipeline::load(file, {}, {"dataset"}).stages().size(), 1u);
}

TEST(ConfigErrors, DuplicateKey) {
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n    with: {output: a.txt, output: b.txt}\n"),
            ":3:27: key \"output\" appears twice in the same map (first at line 3)");
}

TEST(ConfigErrors, ChainNeedsUnmet) {
  // The suggestion that follows names nn.decode_panels when the networks are built.
  const std::string panels = error_of("pipeline:\n  - stage: test.read_text\n  - stage: test.needs_panels\n");
  const std::string expected = ":3:12: stage 'test.needs_panels': needs panels, which no earlier stage provides";
  EXPECT_EQ(panels.substr(0, expected.size()), expected);
  const std::string e = error_of("pipeline:\n  - stage: noise.gaussian\n");
  EXPECT_EQ(e,
            ":2:12: stage 'noise.gaussian': needs cloud, which no earlier stage provides "
            "(put one of these before it: pcl.resample)");
}

TEST(ConfigErrors, NoPipeline) {
  EXPECT_EQ(error_of("plugins: []\n"), ":1:1: no 'pipeline:' list of stages");
  EXPECT_EQ(error_of("pipeline: []\n"), ":1:11: the pipeline has no stages");
  EXPECT_EQ(error_of("pipeline:\n  - stage: test.read_text\n    with: [1]\n"),
            ":3:11: stage 'test.read_text': expected a map of option: value under 'with', got a list");
}

TEST(ConfigErrors, MissingPluginFile) {
  std::string file;
  const std::string e =
      error_of("plugins: [missing/libneuraltailor_stage_x.so]\npipeline:\n  - stage: test.read_text\n", {}, &file);
  const std::string dir = std::filesystem::path(file).parent_path().string();
  EXPECT_EQ(e, ":1:11: plugin " + dir + "/missing/libneuraltailor_stage_x.so: file not found");
}

TEST(ConfigErrors, Overrides) {
  const std::string yaml = "pipeline:\n  - stage: test.read_text\n  - stage: test.model\n";
  std::string file;
  error_of(yaml, {}, &file);
  try {
    Pipeline::load(file, {"test.model.scale=high"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "--set test.model.scale=high: stage 'test.model', option 'scale': expected a number, got \"high\"");
  }
  try {
    Pipeline::load(file, {"test.modl.scale=1"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set: no stage \"test.modl\" in " + file + "; its stages are: test.read_text, test.model");
  }
  try {
    Pipeline::load(file, {"scale"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "--set: \"scale\" is not of the form stage.option=value (e.g. noise.gaussian.sigma=0.3)");
  }
}

TEST(ConfigErrors, MissingConfigFile) {
  try {
    Pipeline::load("/nonexistent/c.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/c.yaml: cannot read the file (does it exist?)");
  }
}

}  // namespace
}  // namespace nt
