// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The body every synthetic garment is made for and draped on, loaded once per
// process: its mesh, its landmarks, and its distance field for collisions.

#include "garment/mesh_io.hpp"
#include "synth/body.hpp"
#include "synth/collision.hpp"
#include "synth/landmarks.hpp"

#include <filesystem>

namespace nt::synth {

struct BodyModel {
  Body body;
  TriangleMesh mesh;  // the same surface in float, for rendering and ray casting
  Landmarks landmarks;
  DistanceField field;
};

// The body of `file` (default_body_model() when empty), built on first use and
// shared after that; thread-safe. The distance field is cached under `cache_dir`
// (none when empty).
const BodyModel& body_model(const std::filesystem::path& file = {}, const std::filesystem::path& cache_dir = {});

}  // namespace nt::synth
