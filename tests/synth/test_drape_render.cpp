// SPDX-License-Identifier: BSD-3-Clause
// The rasteriser draws what is in front, where it is, from the side asked for.
#include "synth/render.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace nt::synth {
namespace {

// Two squares facing the viewer: a red one at z = 1 covering the left half, a blue one at z = 0 everywhere.
struct Scene {
  TriangleMesh red, blue;
  Scene() {
    auto square = [](TriangleMesh& m, float x0, float x1, float z) {
      m.vertices.resize(4, 3);
      m.vertices << x0, 0, z, x1, 0, z, x1, 10, z, x0, 10, z;
      m.faces.resize(2, 3);
      m.faces << 0, 1, 2, 0, 2, 3;
    };
    square(red, 0, 5, 1);
    square(blue, 0, 10, 0);
  }
  std::vector<ColouredMesh> meshes() const { return {{&blue, {0, 0, 1}, {}}, {&red, {1, 0, 0}, {}}}; }
};

const std::uint8_t* pixel(const Image& im, int x, int y) {
  return &im.rgb[(size_t(y) * size_t(im.width) + size_t(x)) * 3];
}

TEST(Render, NearerSurfacesHideFartherOnes) {
  const Scene scene;
  const Image front = render(scene.meshes(), View::Front, 100, 100);
  EXPECT_GT(pixel(front, 25, 50)[0], 100);  // red in front on the left
  EXPECT_EQ(pixel(front, 25, 50)[2], 0);
  EXPECT_EQ(pixel(front, 75, 50)[0], 0);  // blue on the right
  EXPECT_GT(pixel(front, 75, 50)[2], 100);
  EXPECT_EQ(pixel(front, 1, 1)[0], 255);  // the margin stays white
  // From behind, the left half of the picture is the scene's right half: blue is nearer there.
  const Image back = render(scene.meshes(), View::Back, 100, 100);
  EXPECT_GT(pixel(back, 25, 50)[2], 100);
  EXPECT_EQ(pixel(back, 75, 50)[0], 0);  // and the red square is now behind the blue one
}

TEST(Render, TileAndPng) {
  const Image a(30, 20, 0), b(10, 40, 100);
  const Image t = tile({a, b, a}, 2, 5);
  EXPECT_EQ(t.width, 2 * 30 + 3 * 5);
  EXPECT_EQ(t.height, 2 * 40 + 3 * 5);
  EXPECT_EQ(pixel(t, 5, 5)[0], 0);
  EXPECT_EQ(pixel(t, 40, 5)[0], 100);
  const auto file = std::filesystem::temp_directory_path() / "nt_render_test.png";
  write_png(t, file);
  std::ifstream in(file, std::ios::binary);
  char sig[8];
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_NE(label_colour(0), label_colour(1));
}

}  // namespace
}  // namespace nt::synth
