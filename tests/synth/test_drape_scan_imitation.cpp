// SPDX-License-Identifier: BSD-3-Clause
// Scan imitation removes faces hidden behind an occluder and keeps visible ones.
#include "synth/scan_imitation.hpp"

#include <gtest/gtest.h>

namespace nt::synth {
namespace {

// A square in the plane z = z0, centred at (cx, cy), side s, split into n x n cells.
TriangleMesh square(float cx, float cy, float z0, float s, int n) {
  TriangleMesh m;
  m.vertices.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.row(j * (n + 1) + i) << cx - s / 2 + s * i / n, cy - s / 2 + s * j / n, z0;
  m.faces.resize(2 * n * n, 3);
  for (int j = 0, f = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.faces.row(f++) << a, b, d;
      m.faces.row(f++) << a, d, c;
    }
  return m;
}

// A closed cube of side s centred at c (12 triangles).
TriangleMesh cube(const Eigen::Vector3f& c, float s) {
  TriangleMesh m;
  m.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    m.vertices.row(i) << c.x() + (i & 1 ? s : -s) / 2, c.y() + (i & 2 ? s : -s) / 2, c.z() + (i & 4 ? s : -s) / 2;
  m.faces.resize(12, 3);
  m.faces << 0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3;
  return m;
}

TriangleMesh join(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m;
  m.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  m.vertices << a.vertices, b.vertices;
  m.faces.resize(a.faces.rows() + b.faces.rows(), 3);
  m.faces << a.faces, (b.faces.array() + int(a.vertices.rows())).matrix();
  return m;
}

TEST(ScanImitation, RemovesHiddenFacesAndKeepsVisibleOnes) {
  // One patch sealed inside a cube (the "body"), one out in the open.
  const TriangleMesh hidden = square(0, 100, 0, 10, 4), open = square(60, 100, 0, 10, 4);
  const TriangleMesh garment = join(hidden, open);
  const TriangleMesh body = cube({0, 100, 0}, 20);
  const std::vector<bool> keep = visible_faces(garment, body, {});
  ASSERT_EQ(keep.size(), 64u);
  for (int f = 0; f < 32; ++f) EXPECT_FALSE(keep[size_t(f)]) << f;
  for (int f = 32; f < 64; ++f) EXPECT_TRUE(keep[size_t(f)]) << f;

  std::vector<int> map;
  const TriangleMesh scanned = keep_faces(garment, keep, &map);
  EXPECT_EQ(scanned.faces.rows(), 32);
  EXPECT_EQ(scanned.vertices.rows(), 25);
  EXPECT_EQ(map.front(), 25);  // the open patch's first vertex
  EXPECT_TRUE(scanned.vertices.row(0).isApprox(garment.vertices.row(25)));
}

// A horizontal square at height y (the xz-plane), centred on the Y axis.
TriangleMesh horizontal(float y, float s, int n) {
  TriangleMesh m = square(0, 0, 0, s, n);
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i) {
    m.vertices(i, 2) = m.vertices(i, 1);
    m.vertices(i, 1) = y;
  }
  return m;
}

TEST(ScanImitation, ANarrowGapBetweenLayersHidesWhatIsInside) {
  // A small patch between two large sheets 1 cm apart: a ray escapes only through
  // the thin gap at the sheets' edges, so the patch is not seen; the top sheet's
  // centre is seen from above.
  const TriangleMesh top = horizontal(100, 80, 8), bottom = horizontal(99, 80, 8), patch = horizontal(99.5f, 4, 2);
  const TriangleMesh garment = join(join(top, patch), bottom);
  const std::vector<bool> keep = visible_faces(garment, TriangleMesh{}, {});
  ASSERT_EQ(keep.size(), 128u + 8u + 128u);
  for (size_t f = 128; f < 136; ++f) EXPECT_FALSE(keep[f]) << f;
  int centre_kept = 0;
  for (size_t f : {54u, 55u, 56u, 57u, 70u, 71u, 72u, 73u}) centre_kept += keep[f];
  EXPECT_EQ(centre_kept, 8);
}

TEST(ScanImitation, Seeded) {
  const TriangleMesh garment = join(square(0, 100, 0, 10, 6), square(0, 100, 1, 10, 6));
  const TriangleMesh body = cube({0, 80, 0}, 20);
  ScanImitationOptions a, b;
  a.seed = b.seed = 11;
  EXPECT_EQ(visible_faces(garment, body, a), visible_faces(garment, body, b));
}

}  // namespace
}  // namespace nt::synth
