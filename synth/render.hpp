// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Pictures of garments for people to look at: a small software rasteriser
// (orthographic, z-buffered, two-sided Lambert shading) writing PNG.
//
//   nt::synth::Image front = nt::synth::render({{&body, {0.8f, 0.8f, 0.8f}}, {&garment, colours}},
//                                              nt::synth::View::Front, 400, 600);
//   nt::synth::write_png(front, "front.png");

#include "garment/mesh_io.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace nt::synth {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, top row first
  Image() = default;
  Image(int w, int h, std::uint8_t grey = 255) : width(w), height(h), rgb(size_t(w) * size_t(h) * 3, grey) {}
};

struct ColouredMesh {
  const TriangleMesh* mesh = nullptr;
  Eigen::Vector3f colour{0.7f, 0.7f, 0.7f};     // used where vertex_colours is empty
  std::vector<Eigen::Vector3f> vertex_colours;  // optional, one per vertex, 0..1
};

enum class View { Front, Back, Left, Right };

// All meshes fitted together into width x height with a margin.
Image render(const std::vector<ColouredMesh>& meshes, View view, int width, int height);

// Images side by side in rows of `columns`, on white, with `gap` pixels between.
Image tile(const std::vector<Image>& images, int columns, int gap = 8);

// A distinct colour for label `index` (panels of a garment).
Eigen::Vector3f label_colour(int index);

void write_png(const Image& image, const std::filesystem::path& file);  // atomic

}  // namespace nt::synth
