// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The human body garments are draped on: one closed triangle mesh in the world
// frame of FACTS.md (cm, Y up, facing +Z, the body's left is +X).
//
//   nt::synth::Body body = nt::synth::load_body();          // MakeHuman default body
//   nt::synth::Landmarks lm = nt::synth::measure_landmarks(body);

#include "synth/landmarks.hpp"

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace nt::synth {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Body {
  Vertices vertices;  // cm, world frame
  Triangles faces;    // counter-clockwise seen from outside
  std::filesystem::path source;
  std::vector<std::string> skipped_meshes;  // scene meshes left out (eyes, teeth ...)
};

// The MakeHuman default body shipped with assimp's test models (Debian
// assimp-testmodels), compiled in as NT_BODY_MODEL_DEFAULT.
std::filesystem::path default_body_model();

// Reads any format assimp reads. Meshes whose names say they are not skin
// (eyes, brows, lashes, teeth, tongue, hair) are skipped, node transforms are
// applied, coincident vertices are welded, and only the largest connected
// piece is kept. Metres / millimetres become cm (chosen by the height); a
// body facing -Z is turned to face +Z. Throws nt::FileError when the file
// cannot be read or does not look like a standing body.
Body load_body(const std::filesystem::path& file = default_body_model());

// Landmarks measured from horizontal slices of the mesh (landmarks_measure.cpp).
Landmarks measure_landmarks(const Body& body);

// Axis-aligned bounds of the vertices (min in the first row, max in the second).
Eigen::Matrix<double, 2, 3> bounds(const Vertices& vertices);

}  // namespace nt::synth
