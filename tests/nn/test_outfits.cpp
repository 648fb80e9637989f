// SPDX-License-Identifier: BSD-3-Clause
// Outfits of two training garments (nn/training_data.hpp).
#include "garment/geometry.hpp"
#include "nn/training_data.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace nt::nn {
namespace {

using test::rectangle;

// A garment of `type` whose cloud is `dense` points, evenly over y in [low, high]
// at x = `x`, centred on its centroid as load_samples centres it.
TrainingSample garment(const std::string& type, std::vector<Panel> panels, double low, double high, double x,
                       int dense = 400) {
  TrainingSample s;
  s.type = type;
  s.id = type + "/1";
  s.truth.panels = std::move(panels);
  s.tensors = pattern_to_tensors(s.truth, PanelClasses::defaults());
  s.centroid = {x, 0.5 * (low + high), 0};
  torch::Tensor pts = torch::zeros({dense, 3});
  for (int i = 0; i < dense; ++i) {
    pts[i][0] = 0.f;
    pts[i][1] = float(low + (high - low) * (i + 0.5) / dense - s.centroid.y());
  }
  s.points = pts;
  const torch::Tensor shift = torch::tensor({s.centroid.x(), s.centroid.y(), s.centroid.z()}, torch::kFloat64);
  const torch::Tensor present = (s.tensors.edge_counts > 0).to(torch::kFloat64).unsqueeze(-1);
  s.tensors.placement.narrow(-1, 4, 3).sub_(shift * present);
  return s;
}

TEST(Outfits, PairTypesWithoutACommonClassOneAboveTheOther) {
  const PanelClasses classes = PanelClasses::defaults();
  std::vector<TrainingSample> set;
  // A top (120 to 150 cm high), trousers (10 to 100), a jacket sharing the
  // top's front class, and a skirt at the trousers' height.
  set.push_back(garment("tee", {rectangle("top_front", 40, 60, {0, 120, 10}), rectangle("sleeve_lf", 20, 20, {30, 140, 0})},
                        120, 150, 0));
  set.push_back(garment("pants", {rectangle("pant_front_left", 30, 90, {10, 50, 10})}, 10, 100, 4));
  set.push_back(garment("jacket", {rectangle("top_front", 42, 62, {0, 121, 11})}, 118, 152, 0));
  set.push_back(garment("skirt", {rectangle("skirt_front", 50, 60, {0, 70, 10})}, 40, 100, 0));
  DataOptions options;
  const std::vector<TrainingSample> outfits = outfit_samples(set, 60, options, 5);
  ASSERT_EQ(outfits.size(), 60u);
  std::set<std::string> kinds;
  for (const TrainingSample& o : outfits) kinds.insert(o.type);
  // Not tee+jacket (a class in common), not pants+skirt (neither above the
  // other), never the lower garment first.
  EXPECT_EQ(kinds, (std::set<std::string>{"outfit:jacket+pants", "outfit:jacket+skirt", "outfit:tee+pants",
                                          "outfit:tee+skirt"}));

  const TrainingSample* tee_pants = nullptr;
  for (const TrainingSample& o : outfits)
    if (o.type == "outfit:tee+pants") tee_pants = &o;
  ASSERT_NE(tee_pants, nullptr);
  const TrainingSample& tee = set[0];
  const TrainingSample& pants = set[1];
  // Both patterns, both in the slots of their classes.
  EXPECT_EQ(tee_pants->truth.panels.size(), 3u);
  const auto counts = tee_pants->tensors.edge_counts.accessor<int64_t, 1>();
  for (const char* c : {"top_front", "sleeve_lf", "pant_front_left"}) EXPECT_EQ(counts[*classes.index_of(c)], 4) << c;
  EXPECT_EQ((tee_pants->tensors.edge_counts > 0).sum().item<int64_t>(), 3);
  // The centroid weighs the two by their pattern areas (2,800 and 2,700 cm^2).
  const double share = 2800.0 / (2800.0 + 2700.0);
  const Eigen::Vector3d centroid = share * tee.centroid + (1 - share) * pants.centroid;
  EXPECT_NEAR((tee_pants->centroid - centroid).norm(), 0, 1e-9);
  // Translations relative to it: the tee's own, moved by its centroid's offset.
  const int front = *classes.index_of("top_front"), leg = *classes.index_of("pant_front_left");
  const Eigen::Vector3d to_tee = tee.centroid - centroid, to_pants = pants.centroid - centroid;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(tee_pants->tensors.placement[front][4 + k].item<double>(),
                tee.tensors.placement[front][4 + k].item<double>() + to_tee[k], 1e-9);
    EXPECT_NEAR(tee_pants->tensors.placement[leg][4 + k].item<double>(),
                pants.tensors.placement[leg][4 + k].item<double>() + to_pants[k], 1e-9);
  }
  // The cloud: as many points as each garment's, in proportion to the areas,
  // in the pair's frame (the trousers' points at x = 4 in the body's frame).
  ASSERT_EQ(tee_pants->points.size(0), 400);
  const torch::Tensor body_y = tee_pants->points.select(1, 1) + float(centroid.y());
  const torch::Tensor body_x = tee_pants->points.select(1, 0) + float(centroid.x());
  const int64_t from_pants = (body_x > 2).sum().item<int64_t>();
  EXPECT_EQ(from_pants, std::llround((1 - share) * 400));
  EXPECT_NEAR(body_x.max().item<double>(), 4, 1e-4);
  EXPECT_GE(body_y.min().item<double>(), 10 - 1e-3);
  EXPECT_LE(body_y.max().item<double>(), 150 + 1e-3);
  // Shuffled: the first quarter holds both garments' points.
  const int64_t pants_in_prefix = (body_x.narrow(0, 0, 100) > 2).sum().item<int64_t>();
  EXPECT_GT(pants_in_prefix, 20);
  EXPECT_LT(pants_in_prefix, 80);
}

TEST(Outfits, PairAPartWithAGarment) {
  // A bodice (a jumpsuit without its trousers: fewer points than a garment)
  // over waistband trousers, and a tee that shares the bodice's class.
  std::vector<TrainingSample> set;
  set.push_back(garment("part:jumpsuit-pant_front_left", {rectangle("top_front", 40, 40, {0, 125, 10})}, 100, 150, 0,
                        150));
  set.push_back(garment("wb_pants", {rectangle("wb_front", 40, 6, {0, 97, 10}),
                                     rectangle("pant_front_left", 30, 90, {10, 50, 10})},
                        10, 100, 0));
  set.push_back(garment("tee", {rectangle("top_front", 40, 60, {0, 120, 10})}, 110, 150, 0));
  const std::vector<TrainingSample> outfits = outfit_samples(set, 20, DataOptions{}, 3);
  ASSERT_EQ(outfits.size(), 20u);
  const PanelClasses classes = PanelClasses::defaults();
  for (const TrainingSample& o : outfits) {
    ASSERT_TRUE(o.type == "outfit:part:jumpsuit-pant_front_left+wb_pants" || o.type == "outfit:tee+wb_pants")
        << o.type;
    const bool bodice = o.type.find("part:") != std::string::npos;
    // As many points as the smaller cloud: the part's 150 or the tee's 400.
    EXPECT_EQ(o.points.size(0), bodice ? 150 : 400);
    const auto counts = o.tensors.edge_counts.accessor<int64_t, 1>();
    for (const char* c : {"top_front", "wb_front", "pant_front_left"}) EXPECT_EQ(counts[*classes.index_of(c)], 4) << c;
    EXPECT_EQ((o.tensors.edge_counts > 0).sum().item<int64_t>(), 3);
  }
}

TEST(Outfits, KeepWhereEachPointLies) {
  // Garments loaded with their points' classes (for the point segmenter):
  // each outfit point keeps the class of the garment it came from, and the
  // outfit's areas per class are both garments'.
  const PanelClasses classes = PanelClasses::defaults();
  const int front = *classes.index_of("top_front"), leg = *classes.index_of("pant_front_left");
  std::vector<TrainingSample> set;
  set.push_back(garment("tee", {rectangle("top_front", 40, 60, {0, 120, 10})}, 120, 150, 0));
  set.push_back(garment("pants", {rectangle("pant_front_left", 30, 90, {10, 50, 10})}, 10, 100, 4));
  for (auto& [s, slot, area] : {std::tuple{&set[0], front, 2400.0}, std::tuple{&set[1], leg, 2700.0}}) {
    s->point_slots = torch::full({s->points.size(0)}, int64_t(slot), torch::kInt64);
    s->slot_area = torch::zeros({classes.size()}, torch::kFloat64);
    s->slot_area[slot] = area;
    s->slot_moment = torch::zeros({classes.size(), 3}, torch::kFloat64);
    s->area = area;
  }
  const std::vector<TrainingSample> outfits = outfit_samples(set, 3, DataOptions{}, 2);
  ASSERT_EQ(outfits.size(), 3u);
  for (const TrainingSample& o : outfits) {
    ASSERT_TRUE(o.point_slots.defined());
    ASSERT_EQ(o.point_slots.size(0), o.points.size(0));
    const torch::Tensor from_pants = (o.points.select(1, 0) + float(o.centroid.x())) > 2;
    EXPECT_GT(from_pants.sum().item<int64_t>(), 100);
    EXPECT_TRUE(o.point_slots.masked_select(from_pants).eq(leg).all().item<bool>());
    EXPECT_TRUE(o.point_slots.masked_select(~from_pants).eq(front).all().item<bool>());
    EXPECT_DOUBLE_EQ(o.slot_area[front].item<double>(), 2400.0);
    EXPECT_DOUBLE_EQ(o.slot_area[leg].item<double>(), 2700.0);
    EXPECT_DOUBLE_EQ(o.area, 5100.0);
  }
  // Without them (the shape model's training), none.
  set[1].point_slots = torch::Tensor();
  EXPECT_FALSE(outfit_samples(set, 1, DataOptions{}, 2).front().point_slots.defined());
}

TEST(Outfits, NoneWhenNoTwoTypesCanBeWornTogether) {
  std::vector<TrainingSample> set;
  set.push_back(garment("tee", {rectangle("top_front", 40, 60, {0, 120, 10})}, 120, 150, 0));
  set.push_back(garment("jacket", {rectangle("top_front", 42, 62, {0, 121, 11})}, 100, 152, 0));
  EXPECT_TRUE(outfit_samples(set, 10, DataOptions{}, 1).empty());
}

}  // namespace
}  // namespace nt::nn
