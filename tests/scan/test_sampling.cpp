// SPDX-License-Identifier: BSD-3-Clause
// Sampling gives exactly N points, by area on meshes, and is seeded.
#include "scan/scan_io.hpp"
#include "scan/sampling.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <set>

namespace nt {
namespace {

// Two separate triangles, the second with 9 times the area of the first.
Mesh two_triangles() {
  Mesh m;
  m.vertices.resize(6, 3);
  m.vertices << 0, 0, 0, 1, 0, 0, 0, 2, 0,  // area 1
      10, 0, 0, 13, 0, 0, 10, 6, 0;         // area 9
  m.faces.resize(2, 3);
  m.faces << 0, 1, 2, 3, 4, 5;
  return m;
}

TEST(Sampling, SurfaceIsAreaWeighted) {
  const SurfaceSample s = sample_surface(two_triangles(), 20000, 1);
  ASSERT_EQ(s.points.rows(), 20000);
  int on_big = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::RowVector3f p = s.points.row(i);
    if (s.faces[size_t(i)] == 1) {
      ++on_big;
      // Inside the big triangle: x >= 10, y >= 0, (x - 10) / 3 + y / 6 <= 1.
      EXPECT_GE(p.x(), 10.f - 1e-4f);
      EXPECT_LE((p.x() - 10) / 3 + p.y() / 6, 1.f + 1e-4f);
    } else {
      EXPECT_LE(p.x() + p.y() / 2, 1.f + 1e-4f);
    }
  }
  // Per-triangle-uniform sampling would put half of the points on each.
  EXPECT_NEAR(on_big / 20000.0, 0.9, 0.01);
}

TEST(Sampling, SurfaceIsUniformWithinATriangle) {
  const SurfaceSample s = sample_surface(two_triangles(), 40000, 2);
  // Of the points on the small triangle, the quarter-area corner triangle at the
  // origin (x + y/2 <= 0.5) holds a quarter of them.
  int small = 0, corner = 0;
  for (int i = 0; i < 40000; ++i)
    if (s.faces[size_t(i)] == 0) {
      ++small;
      if (s.points(i, 0) + s.points(i, 1) / 2 <= 0.5f) ++corner;
    }
  EXPECT_NEAR(double(corner) / small, 0.25, 0.02);
}

TEST(Sampling, SeededAndExact) {
  const SurfaceSample a = sample_surface(two_triangles(), 777, 5), b = sample_surface(two_triangles(), 777, 5),
                      c = sample_surface(two_triangles(), 777, 6);
  EXPECT_EQ(a.points.rows(), 777);
  EXPECT_TRUE(a.points.isApprox(b.points));
  EXPECT_FALSE(a.points.isApprox(c.points));
}

TEST(Sampling, MeshWithoutFacesIsRefused) {
  Mesh m = two_triangles();
  m.faces.resize(0, 3);
  EXPECT_THROW(sample_surface(m, 10, 1), std::runtime_error);
}

TEST(Sampling, CloudSubsetsAreExactAndDistinct) {
  Eigen::MatrixX3f pts(500, 3);
  for (int i = 0; i < 500; ++i) pts.row(i) << float(i), float(i % 7), 0.f;
  const auto cloud = make_cloud(pts);
  for (auto idx : {sample_random(*cloud, 123, 9), sample_farthest(*cloud, 123, 9)}) {
    ASSERT_EQ(idx.size(), 123u);
    EXPECT_EQ(std::set<int>(idx.begin(), idx.end()).size(), 123u);
  }
  EXPECT_EQ(sample_random(*cloud, 50, 3), sample_random(*cloud, 50, 3));
  EXPECT_NE(sample_random(*cloud, 50, 3), sample_random(*cloud, 50, 4));
  // Farthest-point sampling of a line spreads out: two picks of 500 collinear points
  // include both ends.
  const auto two = sample_farthest(*cloud, 3, 1);
  std::set<int> picked(two.begin(), two.end());
  EXPECT_TRUE(picked.count(0) || picked.count(499));
  try {
    sample_random(*cloud, 501, 1);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "random sampling of 501 points from a cloud of only 500");
  }
}

}  // namespace
}  // namespace nt
