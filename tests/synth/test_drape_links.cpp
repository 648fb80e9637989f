// SPDX-License-Identifier: BSD-3-Clause
// The cloth solver's link projections (synth/drape_links.hpp): what one pass
// does to a link, and the AVX-512 path against the scalar one.
#include "synth/drape_links.hpp"

#include <gtest/gtest.h>

#include <random>

namespace nt::synth::detail {
namespace {

std::vector<Vec> random_positions(std::size_t n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<Vec> x(n);
  for (Vec& p : x) p = Vec(u(rng), u(rng), u(rng));
  return x;
}

// Links between random vertex pairs (many groups, most of them not a multiple
// of 8 long), a third near their rest length, one of no length.
std::vector<Link> random_links(const std::vector<Vec>& x, std::size_t count, std::mt19937& rng) {
  std::uniform_int_distribution<int> vertex(0, static_cast<int>(x.size()) - 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Link> out;
  while (out.size() < count) {
    const int a = vertex(rng), b = vertex(rng);
    if (a == b) continue;
    const double length = (x[a] - x[b]).norm();
    const double rest = out.size() % 3 == 0 ? length * (0.85 + 0.3 * u(rng)) : 20 * u(rng);
    const double ka = u(rng), kb = u(rng) * (1 - ka);
    out.push_back({a, b, rest, ka, kb, 1 / (rest * rest)});
  }
  return out;
}

TEST(DrapeLinks, OnePassBringsSeparateLinksToTheirRestLength) {
  // Separate links (no shared vertex): one group, 13 links = a block of 8
  // and a tail of 5. Far from rest the projection is exact; near it, first
  // order; the ends move in the ratio of their weights.
  std::vector<Vec> x;
  std::vector<Link> ls;
  for (int i = 0; i < 13; ++i) {
    const double stretch = i % 2 ? 1.02 : 2.5;  // near rest / far from it
    x.push_back(Vec(i, 0, 0));
    x.push_back(Vec(i, 3 * stretch, 4 * stretch));
    ls.push_back({2 * i, 2 * i + 1, 5.0, 0.25, 0.75, 1 / 25.0});
  }
  for (bool simd : {false, true}) {
    std::vector<Vec> y = x;
    LinkGroups(ls, x.size()).project_all(y, false, simd);
    for (int i = 0; i < 13; ++i) {
      const double length = (y[2 * i] - y[2 * i + 1]).norm();
      EXPECT_NEAR(length, 5.0, i % 2 ? 0.01 : 1e-12) << "link " << i << (simd ? " (simd)" : "");
      const double moved_a = (y[2 * i] - x[2 * i]).norm(), moved_b = (y[2 * i + 1] - x[2 * i + 1]).norm();
      EXPECT_NEAR(moved_b, 3 * moved_a, 1e-12) << "link " << i;
      EXPECT_GT(moved_a, 0.01) << "link " << i;
    }
  }
}

TEST(DrapeLinks, ALinkOfNoLengthIsLeftAlone) {
  std::vector<Vec> x = {Vec(1, 2, 3), Vec(1, 2, 3), Vec(0, 0, 0), Vec(0, 10, 0)};
  const std::vector<Link> ls = {{0, 1, 2.0, 0.5, 0.5, 0.25}, {2, 3, 5.0, 0.5, 0.5, 1 / 25.0}};
  for (bool simd : {false, true}) {
    std::vector<Vec> y = x;
    LinkGroups(ls, x.size()).project_all(y, false, simd);
    EXPECT_EQ(y[0], x[0]);
    EXPECT_EQ(y[1], x[1]);
    EXPECT_NEAR((y[2] - y[3]).norm(), 5.0, 1e-12);
  }
}

TEST(DrapeLinks, VectorPassesGiveTheScalarLoopsBits) {
  if (!simd_projections_available()) GTEST_SKIP() << "this CPU has no AVX-512";
  std::mt19937 rng(7);
  const std::vector<Vec> start = random_positions(61, rng);
  const LinkGroups groups(random_links(start, 403, rng), start.size());
  for (bool backward : {false, true}) {
    std::vector<Vec> scalar = start, vector = start;
    for (int pass = 0; pass < 5; ++pass) {
      groups.project_all(scalar, backward, false);
      groups.project_all(vector, backward, true);
    }
    double moved = 0;
    for (std::size_t i = 0; i < start.size(); ++i) {
      moved = std::max(moved, (scalar[i] - start[i]).norm());
      EXPECT_EQ(vector[i].x(), scalar[i].x()) << "vertex " << i << (backward ? " (backward)" : "");
      EXPECT_EQ(vector[i].y(), scalar[i].y()) << "vertex " << i;
      EXPECT_EQ(vector[i].z(), scalar[i].z()) << "vertex " << i;
    }
    EXPECT_GT(moved, 1.0);
  }
}

}  // namespace
}  // namespace nt::synth::detail
