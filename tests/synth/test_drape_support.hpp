// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared fixtures of the drape tests: the default body, its landmarks and its
// distance field, each built once per test program.

#include "synth/body.hpp"
#include "synth/collision.hpp"

#include <filesystem>

namespace nt::synth::test {

inline const Body& default_body() {
  static const Body body = load_body();
  return body;
}
inline const Landmarks& default_landmarks() {
  static const Landmarks lm = measure_landmarks(default_body());
  return lm;
}
inline std::filesystem::path cache_dir() { return std::filesystem::temp_directory_path() / "neuraltailor_test_cache"; }
inline const DistanceField& body_field() {
  static const DistanceField field =
      DistanceField::build_cached(default_body().vertices, default_body().faces, cache_dir());
  return field;
}

// A closed axis-aligned box, faces outward.
inline void box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Vertices& v, Triangles& f) {
  v.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    v.row(i) << (i & 1 ? hi.x() : lo.x()), (i & 2 ? hi.y() : lo.y()), (i & 4 ? hi.z() : lo.z());
  f.resize(12, 3);
  f << 0, 2, 1, 1, 2, 3,  // z = lo
      4, 5, 6, 5, 7, 6,   // z = hi
      0, 1, 4, 1, 5, 4,   // y = lo
      2, 6, 3, 3, 6, 7,   // y = hi
      0, 4, 2, 2, 4, 6,   // x = lo
      1, 3, 5, 3, 7, 5;   // x = hi
}

}  // namespace nt::synth::test
