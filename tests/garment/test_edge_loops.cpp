// SPDX-License-Identifier: BSD-3-Clause
#include "garment/edge_loops.hpp"

#include "garment/errors.hpp"
#include "garment/geometry.hpp"
#include "garment/specification.hpp"
#include "test_support.hpp"

#include <algorithm>

namespace nt {
namespace {

// tests/data/specs/clockwise.json before normalization: "square" runs clockwise
// (10,10) -> (10,0) -> (0,0) -> (0,10) with edge 1 curved (0.3, 0.2), control (7, -2).
Panel clockwise_square() {
  Panel p;
  p.name = "square";
  p.vertices = {{10, 0}, {0, 0}, {0, 10}, {10, 10}};
  p.edges = {{3, 0, false, {0, 0}}, {0, 1, true, {0.3, 0.2}}, {1, 2, false, {0, 0}}, {2, 3, false, {0, 0}}};
  return p;
}

TEST(EdgeLoops, ClockwiseLoopIsReversedAndStartsLowLeft) {
  Panel p = clockwise_square();
  const Eigen::Vector2d control_before = control_point(p, 1);
  EXPECT_FALSE(edge_loop_is_normalized(p));
  const std::vector<int> new_index = normalize_edge_loop(p);

  // Reversed: old 3, 2, 1, 0 with endpoints swapped; rotated to start at vertex 1 = (0, 0).
  ASSERT_EQ(p.edges.size(), 4u);
  EXPECT_EQ(p.edges[0], (Edge{1, 0, true, {0.7, -0.2}}));
  EXPECT_EQ(p.edges[1], (Edge{0, 3, false, {0, 0}}));
  EXPECT_EQ(p.edges[2], (Edge{3, 2, false, {0, 0}}));
  EXPECT_EQ(p.edges[3], (Edge{2, 1, false, {0, 0}}));
  EXPECT_EQ(new_index, (std::vector<int>{1, 0, 3, 2}));

  // The curve itself has not moved, and the loop now runs counter-clockwise.
  EXPECT_TRUE(control_point(p, 0).isApprox(control_before, 1e-12));
  EXPECT_TRUE(control_point(p, 0).isApprox(Eigen::Vector2d(7, -2), 1e-12));
  EXPECT_GT(signed_area(p), 0);
  EXPECT_TRUE(edge_loop_is_normalized(p));
}

TEST(EdgeLoops, NormalizingTwiceChangesNothing) {
  Panel p = clockwise_square();
  normalize_edge_loop(p);
  const Panel once = p;
  EXPECT_EQ(normalize_edge_loop(p), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(p, once);
}

TEST(EdgeLoops, CounterClockwiseLoopIsOnlyRotated) {
  Panel p = test::rectangle("r", 8, 4);
  std::rotate(p.edges.begin(), p.edges.begin() + 2, p.edges.end());  // starts at (8, 4)
  EXPECT_EQ(normalize_edge_loop(p), (std::vector<int>{2, 3, 0, 1}));
  EXPECT_EQ(p, test::rectangle("r", 8, 4));
}

TEST(EdgeLoops, StitchesFollowTheirEdges) {
  Pattern pattern;
  pattern.panels = {clockwise_square(), test::rectangle("strip", 10, 3)};
  pattern.stitches = {{{"square", 1}, {"strip", 2}}, {{"strip", 1}, {"square", 0}}};
  normalize_edge_loops(pattern);
  EXPECT_EQ(pattern.stitches[0].a, (EdgeRef{"square", 0}));
  EXPECT_EQ(pattern.stitches[0].b, (EdgeRef{"strip", 2}));
  EXPECT_EQ(pattern.stitches[1].a, (EdgeRef{"strip", 1}));
  EXPECT_EQ(pattern.stitches[1].b, (EdgeRef{"square", 1}));
}

TEST(EdgeLoops, ReadingAnUnnormalizedFileNormalizesIt) {
  const Pattern pattern = read_specification(test::spec_file("clockwise.json"));
  Panel expected = clockwise_square();
  normalize_edge_loop(expected);
  expected.translation = {1, 2, 3};
  ASSERT_NE(pattern.find("square"), nullptr);
  EXPECT_EQ(*pattern.find("square"), expected);
  ASSERT_EQ(pattern.stitches.size(), 2u);
  EXPECT_EQ(pattern.stitches[0].a, (EdgeRef{"square", 0}));  // file: square edge 1
  EXPECT_EQ(pattern.stitches[0].b, (EdgeRef{"strip", 2}));
  EXPECT_EQ(pattern.stitches[1].a, (EdgeRef{"square", 1}));  // file: square edge 0
  EXPECT_EQ(pattern.stitches[1].b, (EdgeRef{"strip", 1}));
}

TEST(EdgeLoops, MissingVertexIsAPatternError) {
  Panel p = test::rectangle("r", 1, 1);
  p.edges[2].end = 9;
  const std::string message = test::message_of<PatternError>([&] { normalize_edge_loop(p); });
  EXPECT_NE(message.find("panel 'r': edges[2]"), std::string::npos) << message;
}

}  // namespace
}  // namespace nt
