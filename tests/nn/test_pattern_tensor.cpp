// SPDX-License-Identifier: BSD-3-Clause
#include "garment/errors.hpp"
#include "garment/metrics.hpp"
#include "garment/placement.hpp"
#include "nn/pattern_tensor.hpp"
#include "nn/standardization.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace nt::nn {
namespace {

void expect_same_pattern(const Pattern& original, const Pattern& back) {
  ASSERT_EQ(back.panels.size(), original.panels.size());
  for (const Panel& o : original.panels) {
    const Panel* b = back.find(o.name);
    ASSERT_NE(b, nullptr) << o.name;
    ASSERT_EQ(b->vertices.size(), o.vertices.size()) << o.name;
    for (std::size_t i = 0; i < o.vertices.size(); ++i)
      EXPECT_LT((b->vertices[i] - o.vertices[i]).norm(), 1e-9) << o.name << " vertex " << i;
    ASSERT_EQ(b->edges.size(), o.edges.size());
    for (std::size_t i = 0; i < o.edges.size(); ++i) {
      EXPECT_EQ(b->edges[i].start, o.edges[i].start);
      EXPECT_EQ(b->edges[i].end, o.edges[i].end);
      EXPECT_EQ(b->edges[i].curved, o.edges[i].curved);
      EXPECT_LT((b->edges[i].curvature - o.edges[i].curvature).norm(), 1e-9);
    }
    EXPECT_LT((panel_rotation(*b) - panel_rotation(o)).norm(), 1e-9) << o.name;
    EXPECT_LT((b->translation - o.translation).norm(), 1e-9) << o.name;
  }
  EXPECT_EQ(back.stitches.size(), original.stitches.size());
  for (std::size_t i = 0; i < original.stitches.size(); ++i) {
    EXPECT_EQ(back.stitches[i].a, original.stitches[i].a);
    EXPECT_EQ(back.stitches[i].b, original.stitches[i].b);
  }
}

TEST(PatternTensors, LayoutFollowsTheClassSlots) {
  const PanelClasses classes = PanelClasses::defaults();
  const PatternTensors t = pattern_to_tensors(test::three_panel_pattern(), classes);
  EXPECT_EQ(t.edges.sizes(), (std::vector<int64_t>{23, 14, 4}));
  EXPECT_EQ(t.placement.sizes(), (std::vector<int64_t>{23, 7}));
  const int front = *classes.index_of("top_front"), sleeve = *classes.index_of("sleeve_lf");
  EXPECT_EQ(t.edge_counts[front].item<int64_t>(), 5);
  EXPECT_EQ(t.edge_counts[sleeve].item<int64_t>(), 3);
  EXPECT_EQ(t.edge_counts.sum().item<int64_t>(), 12);
  // Edge 1 of the front: (40, 0) -> (42, 55), straight.
  EXPECT_DOUBLE_EQ(t.edges[front][1][0].item<double>(), 2.0);
  EXPECT_DOUBLE_EQ(t.edges[front][1][1].item<double>(), 55.0);
  EXPECT_DOUBLE_EQ(t.edges[front][0][2].item<double>(), 0.4);
  // A straight edge's control point is its midpoint: (0.5, 0), continuous with slight curves.
  EXPECT_DOUBLE_EQ(t.edges[front][1][2].item<double>(), 0.5);
  EXPECT_DOUBLE_EQ(t.edges[front][1][3].item<double>(), 0.0);
  EXPECT_EQ(t.edges[front].narrow(0, 5, 9).abs().sum().item<double>(), 0.0);  // padding
  EXPECT_EQ(t.placement[*classes.index_of("skirt_front")].abs().sum().item<double>(), 0.0);
  // Quaternion w >= 0 and the universal translation of the front (top midpoint, rotated 5 deg about x).
  const Pattern pattern = test::three_panel_pattern();
  const Eigen::Vector3d u = universal_translation(pattern.panels[0]);
  for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(t.placement[front][4 + j].item<double>(), u[j]);
  EXPECT_GE(t.placement[front][3].item<double>(), 0.0);
}

TEST(PatternTensors, RoundTripIsExact) {
  const PanelClasses classes = PanelClasses::defaults();
  const Pattern original = test::three_panel_pattern();
  const Pattern back = pattern_from_tensors(pattern_to_tensors(original, classes), classes);
  expect_same_pattern(original, back);
  // Euler angles come back as such where they are in the canonical range.
  EXPECT_LT((back.find("sleeve_lf")->rotation_deg - Eigen::Vector3d(10, 35, -60)).norm(), 1e-9);
}

TEST(PatternTensors, ShiftedPanelKeepsItsWorldPosition) {
  const PanelClasses classes = PanelClasses::defaults();
  Pattern shifted = test::three_panel_pattern();
  for (Eigen::Vector2d& v : shifted.panels[2].vertices) v += Eigen::Vector2d(7, -3);
  const Pattern back = pattern_from_tensors(pattern_to_tensors(shifted, classes), classes);
  const Panel& a = shifted.panels[2];
  const Panel& b = *back.find("sleeve_lf");
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    EXPECT_LT((to_world(a, a.vertices[i]) - to_world(b, b.vertices[i])).norm(), 1e-9);
}

TEST(PatternTensors, RefusesTwoPanelsOfOneClassAndUnknownClasses) {
  Pattern p = test::three_panel_pattern();
  p.panels[1].panel_class = "top_front";
  EXPECT_THROW(pattern_to_tensors(p, PanelClasses::defaults()), PatternError);
  Pattern q = test::three_panel_pattern();
  q.panels[1].name = "cape";
  EXPECT_THROW(pattern_to_tensors(q, PanelClasses::defaults()), PatternError);
}

TEST(Standardization, FitsRealRowsAndInvertsExactly) {
  const PanelClasses classes = PanelClasses::defaults();
  Pattern other = test::three_panel_pattern();
  other.panels[0].translation += Eigen::Vector3d(3, -4, 2);
  other.panels[1].vertices[2].x() += 5;
  other.panels[1].vertices[1].x() += 5;
  const std::vector<PatternTensors> set{pattern_to_tensors(test::three_panel_pattern(), classes),
                                        pattern_to_tensors(other, classes)};
  const torch::Tensor cloud = torch::randn({100, 3}, torch::kFloat64) * 10 + 5;
  const Standardization s = fit_standardization(set, {cloud});
  EXPECT_EQ(s.edge_mean[0], 0.0);
  EXPECT_EQ(s.edge_mean[1], 0.0);
  // cx mean over the 24 real rows (not the 2 * 23 * 14 rows with padding).
  const double cx_sum = 2 * (0.4 + 0.55 + 0.3 + 0.5) + 2 * 8 * 0.5;  // + 8 straight edges per pattern at 0.5
  EXPECT_NEAR(s.edge_mean[2], cx_sum / 24, 1e-12);
  EXPECT_NEAR(s.point_mean[0], cloud.select(1, 0).mean().item<double>(), 1e-9);
  const torch::Tensor e = set[1].edges;
  EXPECT_TRUE(torch::allclose(s.unstandardize_edges(s.standardize_edges(e)), e, 0, 1e-12));
  const torch::Tensor pl = set[0].placement;
  const torch::Tensor n = s.standardize_placement(pl);
  const torch::Tensor present = set[0].edge_counts > 0;
  EXPECT_GE(n.index({present}).min().item<double>(), -1e-12);
  EXPECT_LE(n.index({present}).max().item<double>(), 1 + 1e-12);
  EXPECT_TRUE(torch::allclose(s.unstandardize_placement(n), pl, 0, 1e-12));
  EXPECT_TRUE(torch::allclose(s.unstandardize_points(s.standardize_points(cloud)), cloud, 0, 1e-12));
  EXPECT_TRUE(s == parse_standardization(format_standardization(s), "test"));
  EXPECT_THROW(parse_standardization("{\"point_mean\": [1, 2]}", "test"), std::runtime_error);
}

// The network output that reads back as `t`: confident presence and row logits.
GarmentOutput output_of(const PatternTensors& t, const Standardization& s) {
  GarmentOutput o;
  o.edges = s.standardize_edges(t.edges).to(torch::kFloat32);
  o.placement = s.standardize_placement(s.canonical_placement(t.placement)).to(torch::kFloat32);
  o.presence = ((t.edge_counts > 0).to(torch::kFloat32) * 2 - 1) * 10;
  o.rows =
      ((torch::arange(t.edges.size(1)).unsqueeze(0) < t.edge_counts.unsqueeze(1)).to(torch::kFloat32) * 2 - 1) * 10;
  return o;
}

TEST(PredictionReading, ExactOutputsReadBackAsThePattern) {
  const PanelClasses classes = PanelClasses::defaults();
  const Pattern truth = test::three_panel_pattern();
  const PatternTensors t = pattern_to_tensors(truth, classes);
  const Standardization s = fit_standardization({t});
  const PredictedPattern p = pattern_from_prediction(output_of(t, s), s, classes, {});
  ASSERT_EQ(p.pattern.panels.size(), 3u);
  for (const Panel& panel : truth.panels) {
    const Panel& back = *p.pattern.find(panel.name);
    EXPECT_LT(panel_l2_cm(panel, back), 1e-4) << panel.name;
    EXPECT_LT((panel_rotation(panel) - panel_rotation(back)).norm(), 1e-5) << panel.name;
    for (size_t e = 0; e < panel.edges.size(); ++e) EXPECT_EQ(back.edges[e].curved, panel.edges[e].curved);
  }
  EXPECT_TRUE(p.open_loops.empty());
}

TEST(PredictionReading, StraightEdgesStayStraightUnderSmallCurvatureNoise) {
  // Exact edge vectors, curvature off by 0.005: the old read-out took every such
  // edge for a curve with its control point at the start vertex (Panel L2 of
  // centimetres); now the control point moves by 0.005 of the edge length.
  const PanelClasses classes = PanelClasses::defaults();
  const Pattern truth = test::three_panel_pattern();
  const PatternTensors t = pattern_to_tensors(truth, classes);
  const Standardization s = fit_standardization({t});
  PatternTensors noisy = t;
  noisy.edges = t.edges.clone();
  noisy.edges.narrow(-1, 2, 2).add_(0.005);
  const PredictedPattern p = pattern_from_prediction(output_of(noisy, s), s, classes, {});
  for (const Panel& panel : truth.panels) {
    const Panel& back = *p.pattern.find(panel.name);
    EXPECT_LT(panel_l2_cm(panel, back), 0.35) << panel.name;
    for (size_t e = 0; e < panel.edges.size(); ++e)
      EXPECT_EQ(back.edges[e].curved, panel.edges[e].curved) << panel.name << " edge " << e;
  }
}

// A front half as narrow as half the back, read without its other half,
// gets it as its mirror image, open where the front is; off, it does not.
TEST(PredictionReading, AFrontHalfGetsItsOtherHalf) {
  const PanelClasses classes = PanelClasses::defaults();
  Pattern truth = test::three_panel_pattern();
  for (auto& v : truth.find("top_front")->vertices) v.x() *= 0.4;  // 17.6 cm against the back's 38
  PatternTensors t = pattern_to_tensors(truth, classes);
  const Standardization s = fit_standardization({t});
  t.edges[*classes.index_of("top_front")][1][1] -= 5.0;  // the front's loop opens by 5 cm
  const PredictedPattern p = pattern_from_prediction(output_of(t, s), s, classes, {});
  EXPECT_EQ(p.front_halves, "top_front_left added (the front 0.46 of the back's width)");
  const Panel* half = p.pattern.find("top_front_left");
  ASSERT_NE(half, nullptr);
  EXPECT_EQ(half->edges.size(), p.pattern.find("top_front")->edges.size());
  EXPECT_EQ(p.open_loops, (std::vector<std::string>{"top_front", "top_front_left"}));
  PredictionReading off;
  off.front_split_ratio = 0;
  const PredictedPattern q = pattern_from_prediction(output_of(t, s), s, classes, {}, off);
  EXPECT_EQ(q.pattern.find("top_front_left"), nullptr);
  EXPECT_EQ(q.front_halves, "");
  EXPECT_EQ(q.open_loops, std::vector<std::string>{"top_front"});
}

TEST(PredictionReading, EdgesEndAtTheFirstPaddingRowAndLoopsClose) {
  const PanelClasses classes = PanelClasses::defaults();
  const Pattern truth = test::three_panel_pattern();
  PatternTensors t = pattern_to_tensors(truth, classes);
  const Standardization s = fit_standardization({t});
  const int front = *classes.index_of("top_front"), back = *classes.index_of("top_back");
  t.edges[back][1][1] -= 5.0;   // the back's loop opens by 5 cm (beyond 3 cm): a closing edge is added
  t.edges[front][2][0] += 1.0;  // the front's by 1 cm (within 3 cm): the last edge snaps to the start
  GarmentOutput o = output_of(t, s);
  // A real-looking row after the front's first padding row is not an edge: no
  // row is dropped from the middle, none is taken from beyond the end.
  o.rows[front][7] = 10;
  const PredictedPattern p = pattern_from_prediction(o, s, classes, {});
  const Panel& f = *p.pattern.find("top_front");
  EXPECT_EQ(f.edges.size(), 5u);
  EXPECT_EQ(f.edges.back().end, 0);
  const Panel& b = *p.pattern.find("top_back");
  EXPECT_EQ(b.edges.size(), 5u);
  EXPECT_EQ(p.open_loops, std::vector<std::string>{"top_back"});
  EXPECT_LT((b.vertices[4] - Eigen::Vector2d(0, -5)).norm(), 1e-4);
  // A present panel with fewer real rows than min_edges gets min_edges (and,
  // its first three edges ending 65 cm from the start, a closing edge).
  o.rows[front].narrow(0, 1, 13).fill_(-10);
  EXPECT_EQ(pattern_from_prediction(o, s, classes, {}).pattern.find("top_front")->edges.size(), 4u);
}

TEST(PredictionReading, GroupsDecidePresenceTogether) {
  const PanelClasses classes = PanelClasses::defaults();
  Pattern tee = test::three_panel_pattern();
  for (const char* name : {"sleeve_lb", "sleeve_rf", "sleeve_rb"}) {
    Panel sleeve = tee.panels[2];
    sleeve.name = name;
    tee.panels.push_back(sleeve);
  }
  Pattern vest = test::three_panel_pattern();
  vest.panels.pop_back();
  vest.stitches.pop_back();
  const std::vector<PatternTensors> train{pattern_to_tensors(tee, classes), pattern_to_tensors(vest, classes)};
  const PresenceGroups groups = fit_presence_groups(train);
  const int lf = *classes.index_of("sleeve_lf"), lb = *classes.index_of("sleeve_lb"),
            rf = *classes.index_of("sleeve_rf"), rb = *classes.index_of("sleeve_rb"),
            front = *classes.index_of("top_front"), back = *classes.index_of("top_back");
  ASSERT_EQ(groups.groups.size(), 2u);
  EXPECT_EQ(groups.groups[0], (std::vector<int>{front, back}));
  EXPECT_EQ(groups.groups[1], (std::vector<int>{lf, lb, rf, rb}));

  const Standardization s = fit_standardization(train);
  GarmentOutput o = output_of(train[0], s);
  auto logit = [](double p) { return float(std::log(p / (1 - p))); };
  // One sleeve piece sure, three unsure: no sleeves at all (mean 0.375).
  o.presence[lf] = logit(0.9);
  for (int slot : {lb, rf, rb}) o.presence[slot] = logit(0.2);
  EXPECT_EQ(pattern_from_prediction(o, s, classes, groups).pattern.panels.size(), 2u);
  EXPECT_EQ(pattern_from_prediction(o, s, classes, {}).pattern.panels.size(), 3u);  // alone: one sleeve piece of four
  // Three fairly sure, one not: all four (mean 0.525).
  for (int slot : {lf, lb, rf}) o.presence[slot] = logit(0.6);
  o.presence[rb] = logit(0.3);
  EXPECT_EQ(pattern_from_prediction(o, s, classes, groups).pattern.panels.size(), 6u);
}

}  // namespace
}  // namespace nt::nn
