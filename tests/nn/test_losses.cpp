#include "nn/losses.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

namespace nt::nn {
namespace {

ShapeTargets hand_made_targets(Standardization* stats_out = nullptr) {
  const PanelClasses classes = PanelClasses::defaults();
  const PatternTensors t = pattern_to_tensors(test::three_panel_pattern(), classes);
  const Standardization s = fit_standardization({t});
  if (stats_out) *stats_out = s;
  return make_targets({t, t}, s, torch::kFloat64);
}

TEST(Losses, LoopLossIsZeroForClosedPanelsAndPositiveForOpenOnes) {
  const ShapeTargets t = hand_made_targets();
  EXPECT_NEAR(loop_loss(t.edges, t.edge_counts).item<double>(), 0.0, 1e-20);
  torch::Tensor open = t.edges.clone();
  const int front = *PanelClasses::defaults().index_of("top_front");
  open[0][front][1][0] += 0.5;  // one panel of 6 (3 per garment) opens by 0.5 standardized units
  EXPECT_NEAR(loop_loss(open, t.edge_counts).item<double>(), 0.25 / 6, 1e-12);
  // Rows past the true edge count do not enter the loop.
  torch::Tensor beyond = t.edges.clone();
  beyond[0][front][9][0] += 3.0;
  EXPECT_NEAR(loop_loss(beyond, t.edge_counts).item<double>(), 0.0, 1e-20);
}

TEST(Losses, EdgeAndPlacementLossesAreMeanSquaredErrors) {
  const ShapeTargets t = hand_made_targets();
  EXPECT_EQ(edge_loss(t.edges, t.edges).item<double>(), 0.0);
  // Padding rows count: moving one padding feature by 1 costs 1 / (numel).
  torch::Tensor p = t.edges.clone();
  p[1][5][3][2] += 1.0;
  EXPECT_NEAR(edge_loss(p, t.edges).item<double>(), 1.0 / t.edges.numel(), 1e-15);
  torch::Tensor q = t.placement.clone();
  q[0][0][0] += 1.0;  // a quaternion component
  q[0][0][4] += 1.0;  // a translation component
  const double quaternion_numel = 2 * 23 * 4, translation_numel = 2 * 23 * 3;
  EXPECT_NEAR(placement_loss(q, t.placement).item<double>(), 1 / quaternion_numel + 1 / translation_numel, 1e-15);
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

  ShapePrediction prediction;
  prediction.edges = edges;
  prediction.placement = t.placement;
  const ShapeLosses before = shape_losses(prediction, t, 39);
  const ShapeLosses after = shape_losses(prediction, t, 40);
  EXPECT_FALSE(before.tags.similarity.defined());
  EXPECT_NEAR(before.total.item<double>(), 0.0, 1e-20);
  EXPECT_NEAR(after.total.item<double>(),
              (l.similarity + l.separation + l.free_class).item<double>(), 1e-12);
}

}  // namespace
}  // namespace nt::nn
