// SPDX-License-Identifier: BSD-3-Clause
#include "garment/geometry.hpp"

#include "test_support.hpp"

#include <cmath>
#include <stdexcept>

namespace nt {
namespace {

Panel one_edge(const Eigen::Vector2d& s, const Eigen::Vector2d& e, bool curved, const Eigen::Vector2d& curvature) {
  Panel p;
  p.name = "p";
  p.vertices = {s, e};
  p.edges = {{0, 1, curved, curvature}};
  return p;
}

double polyline_length(const std::vector<Eigen::Vector2d>& points) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

TEST(Geometry, StraightEdgeLengthIsChordLength) {
  const Panel p = one_edge({1, 2}, {4, 6}, false, Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(edge_length(p, 0), 5.0);
}

TEST(Geometry, ControlPointFollowsRelativeCurvature) {
  // d = (10, 0), perp(d) = (0, 10): control = s + 0.3 d + 0.2 perp(d).
  const Panel p = one_edge({1, 1}, {11, 1}, true, {0.3, 0.2});
  EXPECT_TRUE(control_point(p, 0).isApprox(Eigen::Vector2d(4, 3)));
  const Eigen::Vector2d back = relative_curvature({1, 1}, {11, 1}, {4, 3});
  EXPECT_NEAR(back.x(), 0.3, 1e-15);
  EXPECT_NEAR(back.y(), 0.2, 1e-15);
  // A straight edge's control point is its midpoint.
  EXPECT_TRUE(control_point(one_edge({0, 0}, {2, 4}, false, {0.9, 0.9}), 0).isApprox(Eigen::Vector2d(1, 2)));
}

TEST(Geometry, SymmetricCurveLengthMatchesClosedForm) {
  // Control (5, 2): the curve is the parabola y = 0.4 x - 0.04 x^2 on [0, 10],
  // whose arc length is 12.5 * (0.4 * sqrt(1.16) + asinh(0.4)).
  const Panel p = one_edge({0, 0}, {10, 0}, true, {0.5, 0.2});
  const double exact = 12.5 * (0.4 * std::sqrt(1.16) + std::asinh(0.4));
  EXPECT_NEAR(edge_length(p, 0), exact, 1e-9 * exact);
  EXPECT_GT(edge_length(p, 0), 10.0 + 1e-3);
}

TEST(Geometry, AsymmetricCurveLengthMatchesFinePolyline) {
  const Panel p = one_edge({-3, 2}, {7, -5}, true, {0.2, -0.6});
  const double fine = polyline_length(sample_edge(p, 0, 200001));
  EXPECT_NEAR(edge_length(p, 0), fine, 1e-8 * fine);
}

TEST(Geometry, CurveDoublingBackHasExactLength) {
  // Control (2, 0) beyond the end (1, 0): x(t) = 4t - 3t^2 runs to 4/3 and back to 1.
  const Panel p = one_edge({0, 0}, {1, 0}, true, {2.0, 0.0});
  EXPECT_NEAR(edge_length(p, 0), 5.0 / 3.0, 1e-9);
}

TEST(Geometry, SampleEdgeIncludesBothEndpoints) {
  const Panel p = one_edge({0, 0}, {10, 0}, true, {0.5, 0.2});
  const auto points = sample_edge(p, 0, 5);
  ASSERT_EQ(points.size(), 5u);
  EXPECT_EQ(points.front(), Eigen::Vector2d(0, 0));
  EXPECT_EQ(points.back(), Eigen::Vector2d(10, 0));
  EXPECT_TRUE(points[2].isApprox(Eigen::Vector2d(5, 1)));  // B(0.5) = (s + 2c + e) / 4
  EXPECT_THROW(sample_edge(p, 0, 1), std::invalid_argument);
  EXPECT_THROW(sample_edge(p, 1, 5), std::out_of_range);
}

TEST(Geometry, SignedAreaCountsCurvesAndOrientation) {
  Panel square = test::rectangle("square", 10, 10);
  EXPECT_DOUBLE_EQ(signed_area(square), 100.0);
  // The bottom edge bulges inward to control (5, 2): the parabolic segment
  // removed is 2/3 of the triangle of base 10 and height 2.
  square.edges[0].curved = true;
  square.edges[0].curvature = {0.5, 0.2};
  EXPECT_NEAR(signed_area(square), 100.0 - 20.0 / 3.0, 1e-12);

  // The same against the area of a finely sampled polygon.
  std::vector<Eigen::Vector2d> ring;
  for (int e = 0; e < 4; ++e) {
    const auto points = sample_edge(square, e, 4001);
    ring.insert(ring.end(), points.begin(), points.end() - 1);
  }
  double twice = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& a = ring[i];
    const auto& b = ring[(i + 1) % ring.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(signed_area(square), twice / 2, 1e-5);

  // Reversed (clockwise) loop: edges swapped, curvature (1 - cx, -cy), area negated.
  Panel reversed = square;
  reversed.edges.clear();
  for (int e = 3; e >= 0; --e) {
    Edge edge = square.edges[e];
    std::swap(edge.start, edge.end);
    if (edge.curved) edge.curvature = {1 - edge.curvature.x(), -edge.curvature.y()};
    reversed.edges.push_back(edge);
  }
  EXPECT_NEAR(signed_area(reversed), -(100.0 - 20.0 / 3.0), 1e-12);
}

TEST(Geometry, SplitEdgeKeepsTheOutlineAndRenumbersTheLoop) {
  Panel square = test::rectangle("square", 10, 10);
  square.edges[0].curved = true;
  square.edges[0].curvature = {0.3, 0.2};
  const double area = signed_area(square), length = edge_length(square, 0);
  const std::vector<Eigen::Vector2d> curve = sample_edge(square, 0, 9);

  Panel split = square;
  split_edge(split, 0);
  ASSERT_EQ(split.edges.size(), 5u);
  ASSERT_EQ(split.vertices.size(), 5u);
  // Still a loop edge i -> i + 1, the new vertex second.
  for (int e = 0; e < 5; ++e) {
    EXPECT_EQ(split.edges[e].start, e);
    EXPECT_EQ(split.edges[e].end, (e + 1) % 5);
  }
  EXPECT_TRUE((split.vertices[1] - edge_point(square, 0, 0.5)).norm() < 1e-12);
  EXPECT_NEAR(signed_area(split), area, 1e-9);
  EXPECT_NEAR(edge_length(split, 0) + edge_length(split, 1), length, 1e-9);
  // The halves trace the original curve: its t = 0.25 and 0.75 are their middles.
  EXPECT_TRUE((edge_point(split, 0, 0.5) - curve[2]).norm() < 1e-12);
  EXPECT_TRUE((edge_point(split, 1, 0.5) - curve[6]).norm() < 1e-12);
  EXPECT_EQ(split.edges[2].curved, false);
  EXPECT_TRUE((split.vertices[2] - square.vertices[1]).norm() == 0);

  // The closing edge (last vertex -> vertex 0): the new vertex goes last; a
  // straight edge gives two straight halves.
  Panel last = test::rectangle("square", 10, 10);
  split_edge(last, 3);
  ASSERT_EQ(last.edges.size(), 5u);
  EXPECT_EQ(last.edges[3].end, 4);
  EXPECT_EQ(last.edges[4].start, 4);
  EXPECT_EQ(last.edges[4].end, 0);
  EXPECT_FALSE(last.edges[3].curved || last.edges[4].curved);
  EXPECT_TRUE((last.vertices[4] - 0.5 * (last.vertices[3] + last.vertices[0])).norm() < 1e-12);
  EXPECT_NEAR(signed_area(last), 100.0, 1e-12);

  // A middle edge of a loop that does not run i -> i + 1 (vertices listed in
  // another order): the new vertex goes after the edge's start, and every
  // index at or past it moves up, the closing edge's included.
  Panel shuffled;
  shuffled.name = "shuffled";
  shuffled.vertices = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  shuffled.edges = {{0, 2, false, {}}, {2, 1, false, {}}, {1, 3, false, {}}, {3, 0, false, {}}};
  split_edge(shuffled, 1);  // (10, 0) -> (10, 10)
  ASSERT_EQ(shuffled.vertices.size(), 5u);
  EXPECT_TRUE((shuffled.vertices[3] - Eigen::Vector2d(10, 5)).norm() < 1e-12);
  const std::vector<std::pair<int, int>> loop{{0, 2}, {2, 3}, {3, 1}, {1, 4}, {4, 0}};
  ASSERT_EQ(shuffled.edges.size(), loop.size());
  for (std::size_t e = 0; e < loop.size(); ++e) {
    EXPECT_EQ(shuffled.edges[e].start, loop[e].first) << e;
    EXPECT_EQ(shuffled.edges[e].end, loop[e].second) << e;
  }
  EXPECT_NEAR(signed_area(shuffled), 100.0, 1e-12);
}

TEST(Geometry, MergeEdgesUndoesASplitAndJoinsACornerByACurveThroughIt) {
  // A split straight edge merged back is the edge it was: straight, the loop
  // and the area as before.
  const Panel square = test::rectangle("square", 10, 10);
  Panel split = square;
  split_edge(split, 1);
  merge_edges(split, 1);
  ASSERT_EQ(split.edges.size(), 4u);
  ASSERT_EQ(split.vertices.size(), 4u);
  for (int e = 0; e < 4; ++e) {
    EXPECT_EQ(split.edges[e].start, e);
    EXPECT_EQ(split.edges[e].end, (e + 1) % 4);
    EXPECT_FALSE(split.edges[e].curved) << e;
    EXPECT_TRUE((split.vertices[e] - square.vertices[e]).norm() < 1e-12) << e;
  }
  EXPECT_NEAR(signed_area(split), 100.0, 1e-12);

  // Two edges at a corner, the last and edge 0: the joined edge is edge 0,
  // from the last edge's start to edge 0's end, a curve through the removed
  // corner (0, 0) at its middle; the other edges keep their indices.
  Panel pentagon;
  pentagon.name = "pentagon";
  pentagon.vertices = {{0, 0}, {10, 0}, {10, 10}, {5, 15}, {0, 10}};
  for (int e = 0; e < 5; ++e) pentagon.edges.push_back({e, (e + 1) % 5, false, {}});
  Panel joined = pentagon;
  merge_edges(joined, 4);
  ASSERT_EQ(joined.edges.size(), 4u);
  ASSERT_EQ(joined.vertices.size(), 4u);
  EXPECT_TRUE(joined.edges[0].curved);
  EXPECT_TRUE((joined.vertices[joined.edges[0].start] - Eigen::Vector2d(0, 10)).norm() < 1e-12);
  EXPECT_TRUE((joined.vertices[joined.edges[0].end] - Eigen::Vector2d(10, 0)).norm() < 1e-12);
  EXPECT_TRUE(edge_point(joined, 0, 0.5).norm() < 1e-12);
  for (int e = 1; e < 4; ++e) {  // edges 1, 2, 3 of the pentagon, unchanged
    EXPECT_TRUE((joined.vertices[joined.edges[e].start] - pentagon.vertices[e]).norm() < 1e-12) << e;
    EXPECT_TRUE((joined.vertices[joined.edges[e].end] - pentagon.vertices[e + 1]).norm() < 1e-12) << e;
  }
  // Its control point is (-5, -5), twice the corner less the chord's middle:
  // the pentagon cut along the chord (0, 10) - (10, 0) is 75, the curve's
  // segment 2/3 of the triangle (0, 10), (-5, -5), (10, 0) of area 100.
  EXPECT_TRUE((control_point(joined, 0) - Eigen::Vector2d(-5, -5)).norm() < 1e-12);
  EXPECT_NEAR(signed_area(joined), 75.0 + 200.0 / 3.0, 1e-9);

  // A triangle cannot lose an edge; nor can edges that start and end at one point.
  Panel triangle = test::rectangle("triangle", 10, 10);
  merge_edges(triangle, 0);
  EXPECT_THROW(merge_edges(triangle, 0), std::invalid_argument);
  Panel folded;
  folded.name = "folded";
  folded.vertices = {{0, 0}, {5, 5}, {0, 0}, {0, 10}};  // edges 0 and 1 go out to (5, 5) and back
  for (int e = 0; e < 4; ++e) folded.edges.push_back({e, (e + 1) % 4, false, {}});
  EXPECT_THROW(merge_edges(folded, 0), std::invalid_argument);
  Panel other = pentagon;
  EXPECT_THROW(merge_edges(other, 7), std::out_of_range);
}

TEST(Geometry, AnOutlineThatCrossesItselfIsFoundCurvesIncluded) {
  Panel square = test::rectangle("square", 10, 10);
  EXPECT_FALSE(outline_crosses_itself(square));
  // The bottom (0, 0) -> (10, 0) curved: its control point (5, 10 cy), its
  // middle half as high. Bulging out, below the square, it crosses nothing;
  // bulging up to 12 cm it cuts through the top.
  Panel bulge = square;
  bulge.edges[0].curved = true;
  bulge.edges[0].curvature = {0.5, -0.4};
  EXPECT_FALSE(outline_crosses_itself(bulge));
  Panel through = square;
  through.edges[0].curved = true;
  through.edges[0].curvature = {0.5, 2.4};
  EXPECT_TRUE(outline_crosses_itself(through));
  // A bow tie: the loop's vertices in the wrong order.
  Panel bow;
  bow.name = "bow";
  bow.vertices = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  for (int e = 0; e < 4; ++e) bow.edges.push_back({e, (e + 1) % 4, false, {}});
  EXPECT_TRUE(outline_crosses_itself(bow));
}

}  // namespace
}  // namespace nt
