// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the design tests: the shipped garment types, loaded once.

#include <filesystem>
#include <string>
#include <vector>

#include "synth/garment_type.hpp"
#include "synth/landmarks.hpp"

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

// The measured landmarks of the shipped body (configs/synth/body_landmarks.json).
inline synth::Landmarks shipped_body_landmarks() {
  return synth::read_landmarks(std::filesystem::path(NT_SOURCE_DIR) / "configs" / "synth" / "body_landmarks.json");
}

}  // namespace nt::test
