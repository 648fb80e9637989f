// SPDX-License-Identifier: BSD-3-Clause
// Pieces for the cutting table: sew line within the chord tolerance, the cut
// line at the seam allowance, notches and grain lines.
#include "garment/cutting.hpp"

#include "garment/geometry.hpp"
#include "garment/specification.hpp"
#include "test_support.hpp"

#include <cmath>

namespace nt {
namespace {

// Two 20 x 30 rectangles stitched along their long sides (edge 1 of a to edge 3 of b).
Pattern two_rectangles() {
  Pattern p;
  p.name = "two";
  p.panels = {test::rectangle("a", 20, 30), test::rectangle("b", 20, 30)};
  p.stitches = {{{"a", 1}, {"b", 3}}};
  return p;
}

TEST(Cutting, ARectangleGetsItsAllowancesEdgeByEdgeWithSquareCorners) {
  CuttingOptions options;
  options.seam_allowance_cm = 1.5;
  options.hem_allowance_cm = 3;
  const CuttingPiece a = cutting_pieces(two_rectangles(), options)[0];
  ASSERT_EQ(a.sew_line.size(), 4u);
  for (const auto& p : a.sew_line) EXPECT_TRUE(p.turn);
  // Edge 1 (x = 20) is stitched: 1.5 cm; the others are hems: 3 cm. Mitred corners.
  const std::vector<Eigen::Vector2d> expected = {{-3, -3}, {21.5, -3}, {21.5, 33}, {-3, 33}};
  ASSERT_EQ(a.cut_line.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR((a.cut_line[i].at - expected[i]).norm(), 0, 1e-12) << i;
    EXPECT_TRUE(a.cut_line[i].turn);
  }
}

TEST(Cutting, StitchedEdgesAreNotchedAtBothEndsAndLongOnesAtTheMiddle) {
  CuttingOptions options;
  options.long_edge_cm = 25;
  const auto pieces = cutting_pieces(two_rectangles(), options);
  ASSERT_EQ(pieces[0].notches.size(), 3u);  // edge 1 is 30 cm long: ends and middle
  ASSERT_EQ(pieces[1].notches.size(), 3u);
  const Notch& middle = pieces[0].notches[1];
  EXPECT_EQ(middle.edge, 1);
  EXPECT_NEAR((middle.at - Eigen::Vector2d(21, 15)).norm(), 0, 1e-12);  // on the cut line
  EXPECT_NEAR((middle.inward - Eigen::Vector2d(-1, 0)).norm(), 0, 1e-12);
  // b's edge 3 (x = 0) runs downwards: the notches still meet a's across the seam.
  EXPECT_NEAR((pieces[1].notches[1].at - Eigen::Vector2d(-1, 15)).norm(), 0, 1e-12);
  EXPECT_NEAR((pieces[1].notches[1].inward - Eigen::Vector2d(1, 0)).norm(), 0, 1e-12);
  options.long_edge_cm = 40;
  EXPECT_EQ(cutting_pieces(two_rectangles(), options)[0].notches.size(), 2u);
  options.notches = false;
  EXPECT_TRUE(cutting_pieces(two_rectangles(), options)[0].notches.empty());
  // The grain line runs along the panel's y axis through its middle.
  EXPECT_NEAR((pieces[0].grain_start - Eigen::Vector2d(10, 4.5)).norm(), 0, 1e-9);
  EXPECT_NEAR((pieces[0].grain_end - Eigen::Vector2d(10, 25.5)).norm(), 0, 1e-9);
}

TEST(Cutting, CurvesAreFlattenedWithinTheToleranceAndTheCutLineKeepsItsDistance) {
  const Pattern skirt = read_specification(test::spec_file("skirt_2_panels.json"));
  for (const double tolerance : {0.1, 0.01}) {
    CuttingOptions options;
    options.chord_tolerance_cm = tolerance;
    options.seam_allowance_cm = options.hem_allowance_cm = 1.0;
    const auto pieces = cutting_pieces(skirt, options);
    ASSERT_EQ(pieces.size(), skirt.panels.size());
    for (size_t k = 0; k < pieces.size(); ++k) {
      const Panel& panel = skirt.panels[k];
      // Points of the true curves lie within the tolerance of the polyline.
      std::vector<OutlinePoint> truth;
      for (int e = 0; e < int(panel.edges.size()); ++e)
        for (const auto& p : sample_edge(panel, e, 200)) truth.push_back({p, false});
      EXPECT_LE(farthest_distance(truth, pieces[k].sew_line), tolerance * 1.0001) << panel.name;
      double length = 0;
      for (int e = 0; e < int(panel.edges.size()); ++e) length += edge_length(panel, e);
      EXPECT_NEAR(outline_length(pieces[k].sew_line), length, length * 1e-3) << panel.name;
      // Every point of the cut line is 1 cm from the sew line (mitred corners only farther).
      EXPECT_NEAR(nearest_distance(pieces[k].cut_line, pieces[k].sew_line), 1.0, 1e-6) << panel.name;
      EXPECT_GT(std::abs(signed_area(panel)), 0);
    }
  }
}

TEST(Cutting, AClockwiseOutlineIsCutOutsideToo) {
  Pattern p = two_rectangles();
  Panel& a = p.panels[0];
  a.vertices = {{0, 0}, {0, 30}, {20, 30}, {20, 0}};  // the same rectangle, clockwise
  const CuttingPiece piece = cutting_pieces(p)[0];
  double low_x = INFINITY;
  for (const auto& q : piece.cut_line) low_x = std::min(low_x, q.at.x());
  EXPECT_NEAR(low_x, -1, 1e-12);  // outside, not 1 cm inside
  // Its only points are the mitred corners, each 1 cm out on both axes.
  EXPECT_NEAR(nearest_distance(piece.cut_line, piece.sew_line), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(farthest_distance(piece.cut_line, piece.sew_line), std::sqrt(2.0), 1e-12);
}

TEST(Cutting, NoAllowanceCutsOnTheSewLine) {
  CuttingOptions options;
  options.seam_allowance_cm = options.hem_allowance_cm = 0;
  const CuttingPiece a = cutting_pieces(two_rectangles(), options)[0];
  ASSERT_EQ(a.cut_line.size(), a.sew_line.size());
  for (size_t i = 0; i < a.cut_line.size(); ++i) EXPECT_EQ(a.cut_line[i].at, a.sew_line[i].at);
}

TEST(Cutting, AnOpenOutlineOrBadOptionsAreRefusedNamingThePanel) {
  Pattern p = two_rectangles();
  p.panels[1].edges[2].end = 0;
  EXPECT_EQ(test::message_of<std::invalid_argument>([&] { cutting_pieces(p); }),
            "panel b: edge 2 ends at vertex 0 but the next edge starts at 3: the outline is not closed");
  CuttingOptions options;
  options.seam_allowance_cm = -1;
  EXPECT_THROW(cutting_pieces(two_rectangles(), options), std::invalid_argument);
  options = {};
  options.chord_tolerance_cm = 0;
  EXPECT_THROW(cutting_pieces(two_rectangles(), options), std::invalid_argument);
}

}  // namespace
}  // namespace nt
