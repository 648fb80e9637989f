// SPDX-License-Identifier: BSD-3-Clause
// Static registration and plugin loading: a good plugin, a broken one, a missing one.
#include "fake_stages.hpp"

#include "pipeline/errors.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/registry.hpp"
#include "stages/builtin.hpp"

#include <gtest/gtest.h>

#include <type_traits>

namespace nt {
namespace {

std::string plugin_error(const std::filesystem::path& file) {
  try {
    Registry::instance().load_plugin(file);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "no error";
}

// A config that loads the example plugin and crops to the box from `min` to [1, 1, 1].
std::filesystem::path crop_box_config(const std::string& min) {
  return test::write_text(test::temp_dir("plugin") / "c.yaml",
                          std::string("plugins: [") + NT_PLUGIN_DIR +
                              "]\npipeline:\n  - stage: test.read_text\n  - stage: pcl.resample\n"
                              "  - stage: pcl.crop_box\n    with: {min: " +
                              min + ", max: [1, 1, 1]}\n");
}

// run() runs on several threads at once: it is const, so a stage that changes
// its members there does not compile.
static_assert(
    std::is_same_v<decltype(static_cast<void (Stage::*)(Packet&) const>(&Stage::run)), void (Stage::*)(Packet&) const>);
static_assert(std::is_same_v<decltype(static_cast<void (Stage::*)(std::vector<Packet>&) const>(&Stage::run)),
                             void (Stage::*)(std::vector<Packet>&) const>);

TEST(Registry, BuiltInStagesRegisterThemselves) {
  link_builtin_stages();
  const auto names = Registry::instance().names();
  for (const char* n :
       {"io.load_scan", "io.write_cloud", "io.write_pattern", "noise.gaussian", "pcl.filter", "pcl.resample"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(Registry::instance().find("noise.gaussian")->origin, "built-in");
  Params p;
  auto stage = Registry::instance().create("noise.gaussian", p);
  EXPECT_EQ(stage->name(), "noise.gaussian");
  EXPECT_EQ(p.names(), (std::vector<std::string>{"sigma", "seed"}));
}

TEST(Registry, LoadsAGoodPluginThroughYaml) {
  const auto file = crop_box_config("[-1, -1, -1]");
  Pipeline p = Pipeline::load(file);
  ASSERT_EQ(p.stages().size(), 3u);
  const StageInfo* info = Registry::instance().find("pcl.crop_box");
  ASSERT_NE(info, nullptr);
  EXPECT_NE(info->origin.find("libneuraltailor_stage_crop_box.so"), std::string::npos);
  // Loading the same file again is a no-op, not a clash.
  EXPECT_EQ(plugin_error(std::string(NT_PLUGIN_DIR) + "/libneuraltailor_stage_crop_box.so"), "no error");
}

TEST(Registry, PluginCheckFailuresAreCaughtAtValidation) {
  const auto file = crop_box_config("[1, -1, -1]");
  try {
    Pipeline::load(file);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() +
                                         ":5:12: stage 'pcl.crop_box': min must be below max on every axis "
                                         "(axis 0: 1.000000 >= 1.000000)");
  }
}

TEST(Registry, RefusesAPluginWithoutAbiSymbols) {
  const std::string f = std::string(NT_TEST_PLUGIN_DIR) + "/libnt_test_no_abi.so";
  EXPECT_EQ(plugin_error(f), "plugin " + f +
                                 ": not a neuraltailor plugin (no neuraltailor_plugin_abi symbol; build it with "
                                 "neuraltailor_add_stage_plugin)");
  EXPECT_EQ(Registry::instance().find("test.no_abi"), nullptr);  // what it registered is gone again
}

TEST(Registry, RefusesAPluginForAnotherAbi) {
  const std::string f = std::string(NT_TEST_PLUGIN_DIR) + "/libnt_test_wrong_abi.so";
  EXPECT_EQ(plugin_error(f), "plugin " + f + ": built for plugin ABI 45 (core 9.9.9), this is ABI 4 (core " +
                                 std::string(NT_VERSION_TEXT) + "); rebuild the plugin against this neuraltailor");
  EXPECT_EQ(Registry::instance().find("test.wrong_abi"), nullptr);
}

TEST(Registry, RefusesAFileThatIsNotASharedObject) {
  const auto dir = test::temp_dir("plugin");
  const auto f = test::write_text(dir / "libneuraltailor_stage_fake.so", std::string(200, 'x'));
  EXPECT_EQ(plugin_error(f), "plugin " + f.string() + ": cannot be loaded: " + f.string() + ": invalid ELF header");
}

TEST(Registry, RefusesAMissingFile) {
  EXPECT_EQ(plugin_error("/nonexistent/libneuraltailor_stage_x.so"),
            "plugin /nonexistent/libneuraltailor_stage_x.so: file not found");
}

TEST(Registry, EnvironmentPathNamesItselfInErrors) {
  setenv("NEURALTAILOR_PLUGIN_PATH", (std::string(NT_PLUGIN_DIR) + ":/nonexistent/libneuraltailor_stage_y.so").c_str(),
         1);
  try {
    Registry::instance().load_plugins_from_environment();
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_STREQ(e.what(),
                 "plugin /nonexistent/libneuraltailor_stage_y.so: file not found (from NEURALTAILOR_PLUGIN_PATH)");
  }
  unsetenv("NEURALTAILOR_PLUGIN_PATH");
  EXPECT_NE(Registry::instance().find("pcl.crop_box"), nullptr);  // the good entry before it was loaded
}

}  // namespace
}  // namespace nt
