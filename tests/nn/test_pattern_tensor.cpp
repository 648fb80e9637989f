#include "garment/errors.hpp"
#include "garment/placement.hpp"
#include "nn/pattern_tensor.hpp"
#include "nn/standardization.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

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
  const double cx_sum = 2 * (0.4 + 0.55 + 0.3 + 0.5);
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

TEST(PredictionReading, PaddingMissingPanelsAndLoopClosure) {
  const PanelClasses classes = PanelClasses::defaults();
  const Pattern truth = test::three_panel_pattern();
  PatternTensors t = pattern_to_tensors(truth, classes);
  Standardization s = fit_standardization({t});
  const int front = *classes.index_of("top_front"), back = *classes.index_of("top_back"),
            sleeve = *classes.index_of("sleeve_lf");
  // Open the back's loop by 5 cm (beyond 3 cm): a closing edge is added.
  t.edges[back][1][1] -= 5.0;
  // Open the front's loop by 1 cm (within 3 cm): the last edge snaps to the start.
  t.edges[front][2][0] += 1.0;
  torch::Tensor edges = s.standardize_edges(t.edges);
  // The sleeve keeps 2 real rows: no panel.
  edges[sleeve][2] = s.edge_padding();
  // Near-padding noise is still padding.
  edges[front][7] = s.edge_padding() + 0.02;
  const PredictedPattern p = pattern_from_prediction(edges.to(torch::kFloat32), s.standardize_placement(t.placement),
                                                     s, classes);
  ASSERT_EQ(p.pattern.panels.size(), 2u);
  EXPECT_EQ(p.pattern.find("sleeve_lf"), nullptr);
  const Panel& f = *p.pattern.find("top_front");
  EXPECT_EQ(f.edges.size(), 5u);
  EXPECT_EQ(f.edges.back().end, 0);
  EXPECT_TRUE(f.edges[0].curved);
  EXPECT_FALSE(f.edges[1].curved);
  const Panel& b = *p.pattern.find("top_back");
  EXPECT_EQ(b.edges.size(), 5u);
  EXPECT_EQ(b.vertices.size(), 5u);
  EXPECT_EQ(p.open_loops, std::vector<std::string>{"top_back"});
  EXPECT_LT((b.vertices[4] - Eigen::Vector2d(0, -5)).norm(), 1e-4);
}

}  // namespace
}  // namespace nt::nn
