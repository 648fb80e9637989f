// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the nn tests: a small hand-made pattern and small network sizes
// (and, from the garment tests' support, scratch folders).

#include "../garment/test_support.hpp"  // ScratchDir
#include "garment/pattern.hpp"
#include "nn/options.hpp"
#include "nn/threads.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace nt::test {

// Replaces `from` (which must be there) by `to` in a saved model's model.json.
inline void edit_description(const std::filesystem::path& folder, const std::string& from, const std::string& to) {
  const std::filesystem::path file = folder / "model.json";
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  ASSERT_NE(text.find(from), std::string::npos) << from;
  text.replace(text.find(from), from.size(), to);
  std::ofstream(file) << text;
}

// Tests run on 2 torch threads, BLAS single-threaded, like the benchmarks.
inline void use_two_threads() {
  static const bool once = [] {
    nn::configure_threads(2);
    return true;
  }();
  (void)once;
}

// Three panels of the default classes: a front with a curved neckline and a
// curved hem, a back rectangle, and a triangle sleeve, placed in 3D, two stitches.
// Each loop starts at the panel origin (0, 0).
inline Pattern three_panel_pattern() {
  Pattern pattern;
  pattern.name = "hand_made";
  Panel front;
  front.name = "top_front";
  front.vertices = {{0, 0}, {40, 0}, {42, 55}, {25, 60}, {-2, 55}};
  for (int i = 0; i < 5; ++i) front.edges.push_back({i, (i + 1) % 5, false, Eigen::Vector2d::Zero()});
  front.edges[0].curved = true;
  front.edges[0].curvature = {0.4, -0.05};
  front.edges[2].curved = true;
  front.edges[2].curvature = {0.55, 0.2};
  front.translation = {-20, 90, 15};
  front.rotation_deg = {5, 0, 0};
  Panel back;
  back.name = "top_back";
  back.vertices = {{0, 0}, {38, 0}, {38, 58}, {0, 58}};
  for (int i = 0; i < 4; ++i) back.edges.push_back({i, (i + 1) % 4, false, Eigen::Vector2d::Zero()});
  back.edges[2].curved = true;
  back.edges[2].curvature = {0.3, 0.1};
  back.translation = {19, 91, -14};
  back.rotation_deg = {-3, 180, 0};
  Panel sleeve;
  sleeve.name = "sleeve_lf";
  sleeve.vertices = {{0, 0}, {30, 2}, {12, 25}};
  for (int i = 0; i < 3; ++i) sleeve.edges.push_back({i, (i + 1) % 3, false, Eigen::Vector2d::Zero()});
  sleeve.edges[1].curved = true;
  sleeve.edges[1].curvature = {0.5, 0.15};
  sleeve.translation = {30, 130, 5};
  sleeve.rotation_deg = {10, 35, -60};
  pattern.panels = {front, back, sleeve};
  pattern.stitches = {{{"top_front", 1}, {"top_back", 3}}, {{"top_front", 3}, {"sleeve_lf", 2}}};
  return pattern;
}

inline nn::PointEncoderOptions small_encoder(bool xyz_skip = true) {
  nn::PointEncoderOptions o;
  o.hidden = {16, 16};
  o.features = 12;
  o.k = 5;
  o.xyz_skip = xyz_skip;
  return o;
}

inline nn::NeuralTailorOptions small_neuraltailor(int64_t classes = 23) {
  nn::NeuralTailorOptions o;
  o.encoder = small_encoder();
  o.attention_hidden = {15, 15};
  o.panel_classes = classes;
  o.decoder.code = 24;
  o.decoder.hidden = 24;
  o.decoder.layers = 2;
  return o;
}

}  // namespace nt::test
