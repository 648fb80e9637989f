// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "pipeline/config.hpp"
#include "pipeline/pipeline.hpp"
#include "stages/builtin.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

namespace nt::test {

// How many times test.read_text ran (to see skips).
extern std::atomic<int> text_runs;
// The largest batch test.batch_sizes was given.
extern std::atomic<int> largest_batch;

// A fresh temporary folder per call.
inline std::filesystem::path temp_dir(const std::string& tag) {
  static int counter = 0;
  auto dir = std::filesystem::temp_directory_path() /
             ("nt_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

// A pipeline of the built-in stages from YAML text (relative paths against
// `base_dir`); `given`: what the packets carry before the first stage.
inline Pipeline pipeline_of(const std::string& yaml, const std::string& base_dir, Data given = Data::None) {
  link_builtin_stages();
  return Pipeline::from_config(parse_yaml(yaml, "test.yaml", base_dir), {}, given);
}

// What running `p` on `packet` throws, or "no error".
inline std::string run_error(const Pipeline& p, Packet& packet) {
  try {
    p.run(packet);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace nt::test
