// SPDX-License-Identifier: BSD-3-Clause
#include "test_drape_support.hpp"

#include "synth/cloth_shapes.hpp"
#include "synth/drape.hpp"
#include "synth/drape_links.hpp"

#include <gtest/gtest.h>

namespace nt::synth {
namespace {

// A 50 x 50 cm table, its top at Y = 4, standing on the floor at Y = -40.
const DistanceField& table() {
  static const DistanceField field = [] {
    Vertices v;
    Triangles t;
    test::box_mesh({-25, -40, -25}, {25, 4, 25}, v, t);
    return DistanceField::build(v, t, {0.5, 8, 3});
  }();
  return field;
}

ClothMesh horizontal_sheet(double width, double depth, double x, double y) {
  return sheet(width, depth, 1.5, [&](const Eigen::Vector3d& r) { return Eigen::Vector3d(r.x() + x, y, r.y()); });
}

// Two sheets 4 cm apart, the facing edges sewn vertex to vertex.
ClothMesh sewn_sheets() {
  ClothMesh a = horizontal_sheet(15, 20, -9.5, 7), b = horizontal_sheet(15, 20, 9.5, 7);
  const Eigen::Index na = a.positions.rows();
  ClothMesh both = a;
  both.positions.conservativeResize(na + b.positions.rows(), 3);
  both.rest_positions.conservativeResize(na + b.positions.rows(), 3);
  both.positions.bottomRows(b.positions.rows()) = b.positions;
  // Apart in the rest layout too: panels are separate pieces.
  both.rest_positions.bottomRows(b.positions.rows()) = b.rest_positions.rowwise() + Eigen::RowVector3d(40, 0, 0);
  both.faces.conservativeResize(a.faces.rows() + b.faces.rows(), 3);
  both.faces.bottomRows(b.faces.rows()) = b.faces.array() + static_cast<int>(na);
  for (Eigen::Index i = 0; i < na; ++i) {
    if (std::abs(a.rest_positions(i, 0) - 7.5) > 1e-9) continue;
    for (Eigen::Index j = 0; j < b.positions.rows(); ++j)
      if (std::abs(b.rest_positions(j, 0) + 7.5) < 1e-9 &&
          std::abs(b.rest_positions(j, 1) - a.rest_positions(i, 1)) < 1e-9)
        both.stitches.push_back({static_cast<int>(i), static_cast<int>(na + j)});
  }
  return both;
}

TEST(DrapeCloth, SheetComesToRestOnTheTableUnstretched) {
  const ClothMesh cloth = horizontal_sheet(30, 30, 0, 8);
  const DrapeResult r = drape(cloth, table());
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_TRUE(r.at_rest);
  const double thickness = DrapeSettings{}.thickness_cm;
  EXPECT_GT(r.positions.col(1).minCoeff(), 4 + thickness - 0.1);  // above the surface by the thickness
  EXPECT_LT(r.positions.col(1).maxCoeff(), 4 + thickness + 0.3);  // and lying flat on it
  EXPECT_LT(r.max_stretch, 0.03);
  EXPECT_LT(r.mean_strain, 0.005);
  EXPECT_EQ(r.penetrating_fraction, 0);
}

TEST(DrapeCloth, SheetOverhangingTheEdgeHangsDown) {
  // A 45 cm sheet, 15 cm of it beyond the table's edge at x = 25: friction
  // holds the part on the table and the rest hangs down along the side.
  const ClothMesh cloth = horizontal_sheet(45, 20, 17.5, 6);
  const DrapeResult r = drape(cloth, table());
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_LT(r.positions.col(1).minCoeff(), 4 - 10);    // hangs ...
  EXPECT_LT(r.positions.col(0).maxCoeff(), 25 + 3);    // ... down, not out
  EXPECT_GT(r.positions.col(0).minCoeff(), -5 - 0.5);  // and did not slide off
  EXPECT_LT(r.max_stretch, 0.05);
  // Two thirds lie on the table: the median vertex went down from 6 to the
  // table's top plus the thickness, however far the rest hangs.
  EXPECT_NEAR(r.median_sink_cm, 6 - (4 + DrapeSettings{}.thickness_cm), 0.3);
}

TEST(DrapeCloth, StitchedSheetsCloseTheirSeam) {
  const ClothMesh cloth = sewn_sheets();
  ASSERT_EQ(cloth.stitches.size(), 14u);  // 20 cm edge, 1.5 cm spacing: 14 rows
  const double before = (cloth.positions.row(cloth.stitches[0][0]) - cloth.positions.row(cloth.stitches[0][1])).norm();
  EXPECT_NEAR(before, 4, 1e-9);
  const DrapeResult r = drape(cloth, table());
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_LE(r.max_stitch_gap_cm, 0.5);
}

TEST(DrapeCloth, SameInputGivesIdenticalOutput) {
  const ClothMesh cloth = sewn_sheets();
  const DrapeResult a = drape(cloth, table()), b = drape(cloth, table());
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_TRUE((a.positions.array() == b.positions.array()).all());
}

TEST(DrapeCloth, VectorProjectionsGiveTheScalarLoopsPositions) {
  if (!detail::simd_projections_available()) GTEST_SKIP() << "this CPU has no AVX-512";
  const ClothMesh cloth = sewn_sheets();
  DrapeSettings scalar;
  scalar.simd = false;
  const DrapeResult a = drape(cloth, table()), b = drape(cloth, table(), scalar);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_GT(a.frames, 20);
  EXPECT_GT((a.positions - cloth.positions).rowwise().norm().maxCoeff(), 1.0);  // it did move
  EXPECT_TRUE((a.positions.array() == b.positions.array()).all());
}

TEST(DrapeCloth, FailedGatesSayWhy) {
  // Without a ramp long enough and with few frames the seam stays open.
  DrapeSettings s;
  s.max_frames = 3;
  s.stitch_ramp_s = 10;
  ClothMesh cloth = sewn_sheets();
  const DrapeResult r = drape(cloth, table(), s);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.failure.find("stitch gap"), std::string::npos) << r.failure;
  EXPECT_EQ(r.failure.find("widest at"), std::string::npos) << r.failure;  // no labels, no seam named
  // With labels, the seam that stayed open is named.
  for (std::size_t k = 0; k < cloth.stitches.size(); ++k) cloth.stitch_labels.push_back("seam " + std::to_string(k));
  const DrapeResult labelled = drape(cloth, table(), s);
  ASSERT_GE(labelled.widest_stitch, 0);
  const double widest = (labelled.positions.row(cloth.stitches[size_t(labelled.widest_stitch)][0]) -
                         labelled.positions.row(cloth.stitches[size_t(labelled.widest_stitch)][1]))
                            .norm();
  EXPECT_DOUBLE_EQ(widest, labelled.max_stitch_gap_cm);
  EXPECT_NE(labelled.failure.find("(widest at seam " + std::to_string(labelled.widest_stitch) + ")"), std::string::npos)
      << labelled.failure;
  cloth.stitch_labels.pop_back();
  EXPECT_THROW(drape(cloth, table(), s), std::invalid_argument);
}

// The gates alone, on measured numbers: each says which limit it crossed and
// by how much; a garment off the body is not on_body; within every limit it passes.
TEST(DrapeGates, EachFailedGateIsNamedWithItsNumbers) {
  DrapeSettings s;
  DrapeResult ok;
  ok.max_stitch_gap_cm = 0.4, ok.penetrating_fraction = 0.005, ok.top_sink_cm = 10, ok.median_sink_cm = 8;
  apply_gates(ok, s);
  EXPECT_TRUE(ok.passed);
  EXPECT_TRUE(ok.on_body);
  EXPECT_EQ(ok.failure, "");

  DrapeResult open = ok;
  open.max_stitch_gap_cm = 2.5, open.widest_stitch = 1;
  apply_gates(open, s, {"front.0:back.0", "front.1:back.3"});
  EXPECT_FALSE(open.passed);
  EXPECT_TRUE(open.on_body);  // an open seam is not a garment off the body
  EXPECT_EQ(open.failure, "stitch gap 2.5 cm > 0.5 cm (widest at front.1:back.3)");

  DrapeResult down = ok;
  down.fell = true, down.lowest_y_cm = -3, down.top_sink_cm = 80, down.median_sink_cm = 70,
  down.penetrating_fraction = 0.02;
  apply_gates(down, s);
  EXPECT_FALSE(down.on_body);
  EXPECT_EQ(down.failure,
            "2 % of vertices more than 0.3 cm inside the body > 1 %; the garment fell to the floor (lowest y -3 cm); "
            "the garment slid down 70 cm (its median vertex) > 25 cm");

  // A part that folds over (a hood falling onto the back: its top 40 cm
  // lower) while the garment stays where it hangs is on the body.
  DrapeResult hood = ok;
  hood.top_sink_cm = 40, hood.median_sink_cm = 2;
  apply_gates(hood, s);
  EXPECT_TRUE(hood.passed) << hood.failure;
  DrapeResult slid = ok;
  slid.top_sink_cm = 30, slid.median_sink_cm = 28;
  apply_gates(slid, s);
  EXPECT_FALSE(slid.on_body);
  EXPECT_EQ(slid.failure, "the garment slid down 28 cm (its median vertex) > 25 cm");

  DrapeResult away = ok;
  away.left_bounds = true;
  apply_gates(away, s);
  EXPECT_FALSE(away.on_body);
  EXPECT_EQ(away.failure, "the garment left the body's bounding box by more than 50 cm");

  DrapeResult broken = ok;
  broken.finite = false, broken.fell = true;
  apply_gates(broken, s);
  EXPECT_EQ(broken.failure, "positions are not finite");  // no position to say more about
  EXPECT_FALSE(broken.on_body);
}

TEST(DrapeCloth, RejectsBrokenCloth) {
  ClothMesh cloth = horizontal_sheet(10, 10, 0, 8);
  cloth.stitches.push_back({0, 0});
  EXPECT_THROW(drape(cloth, table()), std::invalid_argument);
  ClothMesh loose = horizontal_sheet(10, 10, 0, 8);
  loose.positions.conservativeResize(loose.positions.rows() + 1, 3);
  loose.rest_positions.conservativeResize(loose.positions.rows(), 3);
  loose.positions.bottomRows(1).setZero();
  loose.rest_positions.bottomRows(1).setZero();
  EXPECT_THROW(drape(loose, table()), std::invalid_argument);  // a vertex in no triangle
}

TEST(DrapeCloth, TubeSkirtStaysOnTheHips) {
  const Landmarks& lm = test::default_landmarks();
  const ClothMesh skirt = tube_skirt(lm, 45, 2.0);
  const DrapeResult r = drape(skirt, test::body_field());
  EXPECT_TRUE(r.passed) << r.failure;
  const double top = r.positions.col(1).maxCoeff();
  EXPECT_GT(top, lm.hip_height);  // held above the hips' widest part
  EXPECT_LT(top, lm.waist_height + 1);
  EXPECT_LE(r.max_stitch_gap_cm, 0.5);
  EXPECT_LT(r.max_stretch, 0.25);
  EXPECT_LT(r.mean_strain, 0.02);
  EXPECT_TRUE(r.at_rest);
}

TEST(DrapeCloth, TwoPanelTopHangsFromTheShoulders) {
  const Landmarks& lm = test::default_landmarks();
  const ClothMesh top = two_panel_top(lm, 2.0);
  const DrapeResult r = drape(top, test::body_field());
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_GT(r.positions.col(1).maxCoeff(), lm.shoulder_left.y());
  EXPECT_LT(r.top_sink_cm, 5);
  EXPECT_LT(r.mean_strain, 0.02);
  EXPECT_TRUE(r.at_rest);
  // The side seams closed under the arms: both panels' side edges meet at the torso's side.
  for (const auto& [a, b] : top.stitches) EXPECT_LT((r.positions.row(a) - r.positions.row(b)).norm(), 0.5);
}

}  // namespace
}  // namespace nt::synth
