// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the design tests: the shipped garment types, loaded once.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "synth/garment_type.hpp"

namespace nt::test {

inline std::filesystem::path types_dir() {
  return std::filesystem::path(NT_SOURCE_DIR) / "configs" / "synth" / "types";
}

inline const std::vector<synth::GarmentType>& shipped_types() {
  static const std::vector<synth::GarmentType> types = synth::load_garment_types(types_dir());
  return types;
}

inline const synth::GarmentType& shipped_type(const std::string& name) {
  for (const auto& t : shipped_types())
    if (t.name == name) return t;
  throw std::runtime_error("no shipped type " + name);
}

// The measured landmarks of the shipped body (configs/synth/body_landmarks.json),
// read here without the drape part's reader so that this test stays on its own.
inline synth::Landmarks shipped_body_landmarks() {
  std::ifstream in(std::filesystem::path(NT_SOURCE_DIR) / "configs" / "synth" / "body_landmarks.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  synth::Landmarks lm;
  auto point = [&](const char* key, Eigen::Vector3d& p) {
    p = Eigen::Vector3d(j.at(key).at(0).get<double>(), j.at(key).at(1).get<double>(), j.at(key).at(2).get<double>());
  };
  point("neck_base", lm.neck_base);
  point("shoulder_left", lm.shoulder_left);
  point("armpit_left", lm.armpit_left);
  point("elbow_left", lm.elbow_left);
  point("wrist_left", lm.wrist_left);
  point("arm_direction_left", lm.arm_direction_left);
  point("knee_left", lm.knee_left);
  point("ankle_left", lm.ankle_left);
  const std::pair<const char*, double*> scalars[] = {
      {"bust_height", &lm.bust_height},     {"bust_width", &lm.bust_width},         {"bust_depth", &lm.bust_depth},
      {"waist_height", &lm.waist_height},   {"waist_width", &lm.waist_width},       {"waist_depth", &lm.waist_depth},
      {"hip_height", &lm.hip_height},       {"hip_width", &lm.hip_width},           {"hip_depth", &lm.hip_depth},
      {"bust_center_z", &lm.bust_center_z}, {"waist_center_z", &lm.waist_center_z}, {"hip_center_z", &lm.hip_center_z},
      {"crotch_height", &lm.crotch_height}, {"knee_height", &lm.knee_height},       {"ankle_height", &lm.ankle_height},
      {"head_top", &lm.head_top},           {"head_width", &lm.head_width},         {"head_depth", &lm.head_depth}};
  for (const auto& [key, value] : scalars) *value = j.at(key).get<double>();
  return lm;
}

}  // namespace nt::test
