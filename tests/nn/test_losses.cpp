// SPDX-License-Identifier: BSD-3-Clause
#include "nn/losses.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace nt::nn {
namespace {

ShapeTargets hand_made_targets(Standardization* stats_out = nullptr) {
  const PanelClasses classes = PanelClasses::defaults();
  const PatternTensors t = pattern_to_tensors(test::three_panel_pattern(), classes);
  const Standardization s = fit_standardization({t});
  if (stats_out) *stats_out = s;
  return make_targets({t, t}, s, torch::kFloat64, LossScale::of({t, t}));
}

// A prediction that equals the targets, with confident presence and row logits.
ShapePrediction perfect(const ShapeTargets& t) {
  ShapePrediction p;
  p.edges = t.edges.clone();
  p.placement = t.placement.clone();
  p.presence = (t.present * 2 - 1) * 40;
  p.rows = (t.real_rows * 2 - 1) * 40;
  return p;
}

TEST(Losses, LoopLossIsZeroForClosedPanelsAndPositiveForOpenOnes) {
  const ShapeTargets t = hand_made_targets();
  EXPECT_NEAR(loop_loss(t.edges, t).item<double>(), 0.0, 1e-20);
  torch::Tensor open = t.edges.clone();
  const int front = *PanelClasses::defaults().index_of("top_front");
  open[0][front][1][0] += 0.5;  // one panel of 6 (3 per garment) opens by 0.5 standardized units
  EXPECT_NEAR(loop_loss(open, t).item<double>(), 0.25 / 6, 1e-12);
  // Rows past the true edge count do not enter the loop.
  torch::Tensor beyond = t.edges.clone();
  beyond[0][front][9][0] += 3.0;
  EXPECT_NEAR(loop_loss(beyond, t).item<double>(), 0.0, 1e-20);
}

TEST(Losses, EdgeLossCountsRealRowsOnly) {
  const ShapeTargets t = hand_made_targets();
  EXPECT_EQ(edge_loss(t.edges, t).item<double>(), 0.0);
  const int front = *PanelClasses::defaults().index_of("top_front");
  torch::Tensor p = t.edges.clone();
  p[1][5][3][2] += 1.0;      // a padding row of an absent class: free
  p[1][front][9][1] += 7.0;  // a padding row past the front's 5 edges: free
  EXPECT_EQ(edge_loss(p, t).item<double>(), 0.0);
  p[1][front][2][2] += 1.0;  // a real row: 1 / (4 features * 12 rows per garment * 2 garments)
  EXPECT_NEAR(edge_loss(p, t).item<double>(), 1.0 / (4 * 12 * 2), 1e-15);
}

TEST(Losses, PlacementLossIsSignInvariantAndIgnoresAbsentPanels) {
  Standardization s;
  const ShapeTargets t = hand_made_targets(&s);
  EXPECT_NEAR(placement_loss(t.placement, t).item<double>(), 0.0, 1e-20);
  const PanelClasses classes = PanelClasses::defaults();
  const int back = *classes.index_of("top_back"), absent = *classes.index_of("hood_left");
  // -q for the back panel (180 degrees about y, w = 0) is the same rotation: no loss.
  torch::Tensor raw = s.unstandardize_placement(t.placement);
  raw[0][back].narrow(0, 0, 4).neg_();
  torch::Tensor flipped = s.standardize_placement(raw);
  flipped[0][absent] += 5.0;  // an absent class's placement is free
  EXPECT_NEAR(placement_loss(flipped, t).item<double>(), 0.0, 1e-12);
  // A translation error of 1 standardized unit on one of 6 panels.
  torch::Tensor moved = t.placement.clone();
  moved[1][back][5] += 1.0;
  EXPECT_NEAR(placement_loss(moved, t).item<double>(), 1.0 / 6, 1e-12);
}

TEST(Losses, PresenceAndRowLogitsAreBinaryCrossEntropies) {
  const ShapeTargets t = hand_made_targets();
  ShapePrediction p = perfect(t);
  EXPECT_LT(presence_loss(p.presence, t).item<double>(), 1e-15);
  EXPECT_LT(rows_loss(p.rows, t).item<double>(), 1e-15);
  p.presence.zero_();  // probability 1/2 everywhere: log 2 per slot
  EXPECT_NEAR(presence_loss(p.presence, t).item<double>(), std::log(2.0), 1e-12);
  p.rows.zero_();  // over the 14 rows of each present panel: log 2 each, 3 panels per garment
  EXPECT_NEAR(rows_loss(p.rows, t).item<double>(), std::log(2.0), 1e-12);
  // Rows of absent panels do not count.
  ShapePrediction q = perfect(t);
  q.rows[0][*PanelClasses::defaults().index_of("hood_left")].fill_(40.0);
  EXPECT_LT(rows_loss(q.rows, t).item<double>(), 1e-15);
}

TEST(Losses, ABatchLossIsTheMeanOfItsGarmentsLosses) {
  // What makes data-parallel shards exact: with the scale fixed, the loss of two
  // garments is the mean of the two single-garment losses.
  const PanelClasses classes = PanelClasses::defaults();
  Pattern other = test::three_panel_pattern();
  other.panels.pop_back();  // no sleeve
  other.stitches.pop_back();
  const PatternTensors a = pattern_to_tensors(test::three_panel_pattern(), classes),
                       b = pattern_to_tensors(other, classes);
  const Standardization s = fit_standardization({a, b});
  const LossScale scale = LossScale::of({a, b});
  torch::manual_seed(3);
  const ShapeTargets both = make_targets({a, b}, s, torch::kFloat64, scale);
  ShapePrediction p;
  p.edges = both.edges + 0.3 * torch::randn_like(both.edges);
  p.placement = both.placement + 0.2 * torch::randn_like(both.placement);
  p.presence = torch::randn_like(both.present);
  p.rows = torch::randn_like(both.real_rows);
  auto part = [&](int64_t g) {
    ShapePrediction q;
    q.edges = p.edges.narrow(0, g, 1), q.placement = p.placement.narrow(0, g, 1);
    q.presence = p.presence.narrow(0, g, 1), q.rows = p.rows.narrow(0, g, 1);
    return shape_losses(q, make_targets({g == 0 ? a : b}, s, torch::kFloat64, scale)).total.item<double>();
  };
  const double whole = shape_losses(p, both).total.item<double>();
  EXPECT_GT(whole, 0.1);
  EXPECT_NEAR(whole, (part(0) + part(1)) / 2, 1e-12);
}

TEST(Losses, StitchTagLossesAndTheirEpochSwitch) {
  const ShapeTargets t = hand_made_targets();
  const int64_t b = 2, p = 23, e = 14;
  const PanelClasses classes = PanelClasses::defaults();
  const int front = *classes.index_of("top_front"), back = *classes.index_of("top_back"),
            sleeve = *classes.index_of("sleeve_lf");
  torch::Tensor edges = torch::zeros({b, p, e, 8}, torch::kFloat64);
  edges.narrow(-1, 0, 4).copy_(t.edges);
  // Stitch 0: front 1 <-> back 3; stitch 1: front 3 <-> sleeve 2. Tags: equal within a
  // stitch, 1 apart across (squared distance 1 > delta): both tag terms vanish.
  for (int64_t g = 0; g < b; ++g) {
    edges[g][front][1][4] = 0.0;
    edges[g][back][3][4] = 0.0;
    edges[g][front][3][4] = 1.0;
    edges[g][sleeve][2][4] = 1.0;
  }
  StitchTagLosses l = stitch_tag_losses(edges, t, 0.3);
  EXPECT_NEAR(l.similarity.item<double>(), 0.0, 1e-15);
  EXPECT_NEAR(l.separation.item<double>(), 0.0, 1e-15);
  // Pull the second stitch's tags to 0.2 away from the first: separation of the 4
  // cross-stitch pairs is 4 * (0.3 - 0.04) per garment.
  for (int64_t g = 0; g < b; ++g) {
    edges[g][front][3][4] = 0.2;
    edges[g][sleeve][2][4] = 0.2;
  }
  l = stitch_tag_losses(edges, t, 0.3);
  EXPECT_NEAR(l.separation.item<double>(), 4 * 0.26, 1e-12);
  edges[0][sleeve][2][5] = 1.0;  // tags of a stitched pair apart by 1 in garment 0: similarity 1 / 2 garments
  l = stitch_tag_losses(edges, t, 0.3);
  EXPECT_NEAR(l.similarity.item<double>(), 0.5, 1e-12);
  EXPECT_GT(l.free_class.item<double>(), 0.0);

  ShapePrediction prediction = perfect(t);
  prediction.edges = edges;
  const ShapeLosses before = shape_losses(prediction, t, 39);
  const ShapeLosses after = shape_losses(prediction, t, 40);
  EXPECT_FALSE(before.tags.similarity.defined());
  EXPECT_NEAR(before.total.item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(after.total.item<double>(), (l.similarity + l.separation + l.free_class).item<double>(), 1e-12);
}

}  // namespace
}  // namespace nt::nn
