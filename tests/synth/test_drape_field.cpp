// SPDX-License-Identifier: BSD-3-Clause
#include "test_drape_support.hpp"

#include <CGAL/Simple_cartesian.h>
#include <gtest/gtest.h>

#include <random>

namespace nt::synth {
namespace {

using test::body_field;
using test::default_body;
using test::default_landmarks;

TEST(DrapeField, SignIsNegativeInsideAndPositiveOutside) {
  const DistanceField& f = body_field();
  const Landmarks& lm = default_landmarks();
  EXPECT_LT(f.distance({0, lm.waist_height, lm.waist_center_z}), -5);  // belly centre
  EXPECT_LT(f.distance({0, lm.bust_height, lm.bust_center_z}), -5);    // chest / spine
  EXPECT_LT(f.distance(lm.knee_left), -2);
  EXPECT_LT(f.distance({0, lm.head_top - 10, lm.neck_base.z() + 3}), -3);  // inside the skull
  EXPECT_GT(f.distance({0, lm.waist_height, 40}), 20);
  EXPECT_GT(f.distance({0, lm.crotch_height - 10, lm.hip_center_z}), 2);  // between the thighs
  EXPECT_GT(f.distance({0, lm.head_top + 5, 0}), 4);
  EXPECT_GT(f.distance({300, 100, 0}), 200);  // far outside the grid
}

TEST(DrapeField, MatchesBruteForceDistanceAtRandomPoints) {
  using K = CGAL::Simple_cartesian<double>;
  const Body& body = default_body();
  const DistanceField& f = body_field();
  std::vector<K::Triangle_3> triangles;
  auto p = [&](int v) { return K::Point_3(body.vertices(v, 0), body.vertices(v, 1), body.vertices(v, 2)); };
  for (Eigen::Index t = 0; t < body.faces.rows(); ++t)
    triangles.emplace_back(p(body.faces(t, 0)), p(body.faces(t, 1)), p(body.faces(t, 2)));
  std::mt19937 rng(7);
  const auto b = bounds(body.vertices);
  std::uniform_real_distribution<double> ux(b(0, 0) - 5, b(1, 0) + 5), uy(b(0, 1) - 5, b(1, 1) + 5),
      uz(b(0, 2) - 5, b(1, 2) + 5);
  int near_surface = 0;
  for (int i = 0; i < 150; ++i) {
    // Half the points within 3 cm of the surface, where the cloth is.
    Eigen::Vector3d q(ux(rng), uy(rng), uz(rng));
    if (i % 2) {
      const Eigen::Vector3d v =
          body.vertices.row(std::uniform_int_distribution<int>(0, int(body.vertices.rows()) - 1)(rng));
      std::normal_distribution<double> g;
      q = v + Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * std::uniform_real_distribution<double>(0, 3)(rng);
      ++near_surface;
    }
    double best = 1e30;
    const K::Point_3 kq(q.x(), q.y(), q.z());
    for (const auto& t : triangles) best = std::min(best, CGAL::squared_distance(kq, t));
    const double exact = std::sqrt(best), d = f.distance(q);
    // Exact nodes near the surface (0.5 cm grid); beyond the 3 cm band the
    // 2 cm coarse grid, interpolated.
    const double tolerance = exact < DistanceFieldSettings{}.exact_band_cm - 1 ? 0.5 * f.spacing() : 1.0;
    EXPECT_NEAR(std::abs(d), exact, tolerance) << "at " << q.transpose();
  }
  EXPECT_GT(near_surface, 50);
}

TEST(DrapeField, GradientIsTheOutwardNormal) {
  const DistanceField& f = body_field();
  const Landmarks& lm = default_landmarks();
  Eigen::Vector3d n;
  // In front of the belly, above the head, beside the hip.
  f.distance({0, lm.waist_height, lm.waist_center_z + lm.waist_depth / 2 + 2}, n);
  EXPECT_GT(n.z(), 0.9);
  f.distance({0, lm.head_top + 2, lm.neck_base.z() + 2}, n);
  EXPECT_GT(n.y(), 0.8);
  f.distance({lm.hip_width / 2 + 2, lm.hip_height, lm.hip_center_z}, n);
  EXPECT_GT(n.x(), 0.8);
}

// The collision test's query: the same distance as distance(), the normal
// only below the limit (else the caller's vector is left as it was), and
// then the same normal as distance() gives, inside the grid and outside it.
TEST(DrapeField, TheNormalIsGivenOnlyBelowTheLimit) {
  const DistanceField& f = body_field();
  const Landmarks& lm = default_landmarks();
  const Eigen::Vector3d sentinel(7, 8, 9);
  const std::vector<Eigen::Vector3d> points = {
      {0, lm.waist_height, lm.waist_center_z + lm.waist_depth / 2 + 0.2},  // just in front of the belly
      {0, lm.waist_height, lm.waist_center_z},                              // inside
      {lm.hip_width / 2 + 2, lm.hip_height, lm.hip_center_z},              // 2 cm beside the hip
      {0, lm.head_top + 500, 0}};                                           // far outside the grid
  for (const Eigen::Vector3d& p : points) {
    Eigen::Vector3d expected;
    const double d = f.distance(p, expected);
    Eigen::Vector3d n = sentinel;
    EXPECT_EQ(f.distance_within(p, d - 0.01, n), d) << p.transpose();
    EXPECT_EQ(n, sentinel) << "a normal was computed above the limit at " << p.transpose();
    EXPECT_EQ(f.distance_within(p, d + 0.01, n), d) << p.transpose();
    EXPECT_EQ(n, expected) << p.transpose();
    EXPECT_EQ(f.distance(p), d) << p.transpose();
  }
}

TEST(DrapeField, BoxDistancesAndFileRoundTrip) {
  Vertices v;
  Triangles t;
  test::box_mesh({-10, 0, -10}, {10, 4, 10}, v, t);
  const DistanceField f = DistanceField::build(v, t, {0.5, 5, 3});
  EXPECT_NEAR(f.distance({0, 2, 0}), -2, 0.01);
  EXPECT_NEAR(f.distance({0, 7, 0}), 3, 0.01);
  EXPECT_NEAR(f.distance({3, 4.25, -2}), 0.25, 0.01);
  EXPECT_NEAR(f.distance({13, 2, 0}), 3, 0.01);
  const auto file = test::cache_dir() / "box_field.bin";
  std::filesystem::create_directories(test::cache_dir());
  f.save(file);
  const DistanceField g = DistanceField::load(file);
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.3, 1.1, 2.7), Eigen::Vector3d(11, 5, -3)})
    EXPECT_EQ(f.distance(q), g.distance(q));
}

}  // namespace
}  // namespace nt::synth
