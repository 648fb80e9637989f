// SPDX-License-Identifier: BSD-3-Clause
#include "garment/metrics.hpp"
#include "garment/placement.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace nt {
namespace {

// A square top_front, a rectangle top_back and a triangle sleeve_lf, stitched.
Pattern truth_pattern() {
  Pattern p;
  Panel front = test::rectangle("top_front", 10, 10);
  front.translation = {0, 100, 10};
  Panel back = test::rectangle("top_back", 20, 10);
  back.translation = {0, 100, -10};
  back.rotation_deg = {0, 180, 0};
  Panel sleeve;
  sleeve.name = "sleeve_lf";
  sleeve.vertices = {{0, 0}, {8, 0}, {4, 6}};
  for (int i = 0; i < 3; ++i) sleeve.edges.push_back({i, (i + 1) % 3, false, Eigen::Vector2d::Zero()});
  p.panels = {front, back, sleeve};
  p.stitches = {
      {{"top_front", 1}, {"top_back", 3}}, {{"top_front", 3}, {"top_back", 1}}, {{"top_front", 2}, {"sleeve_lf", 2}}};
  return p;
}

TEST(Metrics, ShiftedSquareHasZeroPanelL2) {
  Panel a = test::rectangle("top_front", 10, 10);
  Panel b = a;
  for (Eigen::Vector2d& v : b.vertices) v += Eigen::Vector2d(3, -7);
  EXPECT_NEAR(panel_l2_cm(a, b), 0.0, 1e-12);
}

TEST(Metrics, ScaledSquareHasTheKnownPanelL2) {
  // Points [v0, c0, v1, c1, ...] of a 10 cm square centred at (5, 5): corners at
  // distance 5 sqrt(2), edge midpoints at 5. Scaled by 1.2 every point moves 0.2 of that.
  Panel a = test::rectangle("top_front", 10, 10);
  Panel b = test::rectangle("top_front", 12, 12);
  EXPECT_NEAR(panel_l2_cm(a, b), 0.2 * (5 * std::sqrt(2.0) + 5) / 2, 1e-12);
}

TEST(Metrics, CurvedEdgesUseTheirControlPoints) {
  Panel a = test::rectangle("top_front", 10, 10);
  Panel b = a;
  b.edges[0].curved = true;
  b.edges[0].curvature = {0.5, 0.2};  // the bottom midpoint (5, 0) moves to (5, 2)
  // One of 8 points moves by 2; the means move by 2 / 8 in y.
  const double d = 2.0 / 8;
  const double expected = (7 * d + (2 - d)) / 8;
  EXPECT_NEAR(panel_l2_cm(a, b), expected, 1e-12);
}

TEST(Metrics, APerfectPredictionScoresPerfectly) {
  const Pattern t = truth_pattern();
  const PatternMetrics m = evaluate_pattern(t, t, PanelClasses::defaults());
  EXPECT_TRUE(m.panel_count_correct);
  EXPECT_EQ(m.edge_count_accuracy, 1.0);
  EXPECT_EQ(m.matched_panels, 3);
  EXPECT_NEAR(m.panel_l2_cm(), 0.0, 1e-12);
  EXPECT_NEAR(m.rotation_l2(), 0.0, 1e-12);
  EXPECT_NEAR(m.translation_l2_cm(), 0.0, 1e-12);
  EXPECT_EQ(*m.stitch_precision, 1.0);
  EXPECT_EQ(*m.stitch_recall, 1.0);
}

TEST(Metrics, MissingPanelWrongEdgeCountAndOpenLoop) {
  const Pattern t = truth_pattern();
  Pattern p = t;
  p.panels.pop_back();  // no sleeve
  p.stitches.pop_back();
  PatternMetrics m = evaluate_pattern(t, p, PanelClasses::defaults());
  EXPECT_FALSE(m.panel_count_correct);
  EXPECT_NEAR(m.edge_count_accuracy, 2.0 / 3, 1e-12);
  EXPECT_EQ(m.matched_panels, 2);
  // The front's loop was reported open: its edge count counts as wrong.
  m = evaluate_pattern(t, t, PanelClasses::defaults(), {"top_front"});
  EXPECT_NEAR(m.edge_count_accuracy, 2.0 / 3, 1e-12);
  EXPECT_TRUE(m.panel_count_correct);
}

TEST(Metrics, RotationAndTranslationDistances) {
  const Pattern t = truth_pattern();
  Pattern p = t;
  p.panels[0].translation += Eigen::Vector3d(3, 4, 0);  // universal translation moves 5 cm
  p.panels[2].rotation_deg = {0, 0, 90};
  const PatternMetrics m = evaluate_pattern(t, p, PanelClasses::defaults());
  const double rot = (quaternion_xyzw(quaternion_from_euler_deg({0, 0, 90})) - Eigen::Vector4d(0, 0, 0, 1)).norm();
  EXPECT_NEAR(rot, std::sqrt(2 - std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(m.rotation_l2(), rot / 3, 1e-12);
  // The sleeve's universal anchor moves under rotation too (top midpoint -> another).
  const double sleeve_shift = (universal_translation(p.panels[2]) - universal_translation(t.panels[2])).norm();
  EXPECT_NEAR(m.translation_l2_cm(), (5 + sleeve_shift) / 3, 1e-12);
}

TEST(Metrics, RotationDistanceDoesNotDependOnTheQuaternionSign) {
  // A back panel turned 180 degrees about Y, and a prediction 0.23 degrees off it
  // the other way round: w changes sign, the rotations are nearly equal.
  Pattern t = truth_pattern(), p = t;
  t.panels[0].rotation_deg = {0, 180, 0};
  p.panels[0].rotation_deg = {0, -179.77, 0};
  const double angle = 0.23 * M_PI / 180;
  const PatternMetrics m = evaluate_pattern(t, p, PanelClasses::defaults());
  // |q - p| for unit quaternions half an angle apart: 2 sin(angle / 4); the other two panels are exact.
  EXPECT_NEAR(m.rotation_l2(), 2 * std::sin(angle / 4) / 3, 1e-9);
  EXPECT_LT(m.rotation_l2(), 0.002);
}

TEST(Metrics, StitchPrecisionAndRecall) {
  const Pattern t = truth_pattern();
  Pattern p = t;
  // Keep 2 true stitches, add a false one: precision 2/3, recall 2/3.
  p.stitches = {t.stitches[0],
                {t.stitches[1].b, t.stitches[1].a} /* order does not matter */,
                {{"top_back", 0}, {"sleeve_lf", 0}}};
  p.stitches.erase(p.stitches.begin());
  p.stitches.insert(p.stitches.begin(), t.stitches[2]);
  const PatternMetrics m = evaluate_pattern(t, p, PanelClasses::defaults());
  EXPECT_NEAR(*m.stitch_precision, 2.0 / 3, 1e-12);
  EXPECT_NEAR(*m.stitch_recall, 2.0 / 3, 1e-12);
  Pattern none = t;
  none.stitches.clear();
  EXPECT_FALSE(evaluate_pattern(t, none, PanelClasses::defaults()).stitch_precision.has_value());
  EXPECT_EQ(*evaluate_pattern(t, none, PanelClasses::defaults()).stitch_recall, 0.0);
}

TEST(Metrics, AggregateMeansPerTypeAndOverall) {
  const Pattern t = truth_pattern();
  Pattern missing = t;
  missing.panels.pop_back();
  missing.stitches.pop_back();
  Pattern shifted = t;
  shifted.panels[0].translation += Eigen::Vector3d(0, 0, 6);
  MetricsAggregate all;
  all.add("tee", evaluate_pattern(t, t, PanelClasses::defaults()));
  all.add("tee", evaluate_pattern(t, shifted, PanelClasses::defaults()));
  all.add("dress", evaluate_pattern(t, missing, PanelClasses::defaults()));
  const MetricsSummary s = all.overall();
  EXPECT_EQ(s.patterns, 3);
  EXPECT_NEAR(s.panel_count_accuracy, 2.0 / 3, 1e-12);
  EXPECT_NEAR(s.edge_count_accuracy, (1 + 1 + 2.0 / 3) / 3, 1e-12);
  EXPECT_NEAR(s.translation_l2_cm, 6.0 / 8, 1e-12);  // 8 matched panels, one 6 cm off
  const auto per_type = all.per_type();
  EXPECT_EQ(per_type.at("tee").panel_count_accuracy, 1.0);
  EXPECT_EQ(per_type.at("dress").panel_count_accuracy, 0.0);
  EXPECT_NEAR(per_type.at("dress").stitch_recall, 2.0 / 3, 1e-12);
  // Unseen-type rule: only patterns with the right panel count enter the stitch means.
  EXPECT_EQ(all.overall(true).stitch_patterns, 2);
}

}  // namespace
}  // namespace nt
