// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the garment tests: fixture paths, scratch folders, small panels.

#include "garment/pattern.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace nt::test {

inline std::filesystem::path spec_file(const std::string& name) {
  return std::filesystem::path(NT_TEST_DATA_DIR) / "specs" / name;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh empty folder under /tmp, removed with its content at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    std::string name = (std::filesystem::temp_directory_path() / "nt_test_XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = name;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ignored);
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Axis-aligned w x h rectangle, counter-clockwise from its low-left corner.
inline Panel rectangle(const std::string& name, double w, double h) {
  Panel p;
  p.name = name;
  p.vertices = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  for (int i = 0; i < 4; ++i) p.edges.push_back({i, (i + 1) % 4, false, Eigen::Vector2d::Zero()});
  return p;
}

// The same, unrotated, its low-left corner at `at` in 3D.
inline Panel rectangle(const std::string& name, double w, double h, const Eigen::Vector3d& at) {
  Panel p = rectangle(name, w, h);
  p.translation = at;
  return p;
}

// The message of the exception `f` throws; fails the test if it throws none.
template <typename Exception, typename F>
std::string message_of(F f) {
  try {
    f();
  } catch (const Exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

}  // namespace nt::test
