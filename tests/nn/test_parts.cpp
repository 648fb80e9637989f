// SPDX-License-Identifier: BSD-3-Clause
// Parts of training garments (nn/training_data.hpp): where each cached point
// lies, and garments with a component taken away.
#include "garment/mesh_io.hpp"
#include "garment/specification.hpp"
#include "nn/training_data.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace fs = std::filesystem;

namespace nt::nn {
namespace {

using test::rectangle;

// A top (front and back, 40 x 60 cm each) and two sleeves (20 x 30 cm), each
// flat in its own plane z = const, as one mesh of two triangles per panel
// labelled with its panel's name. The sleeves are sewn to the top; the front to
// the back unless `front_to_back` is false (then only through the left sleeve).
struct Garment {
  Pattern pattern;
  std::map<std::string, double> z;
};

Garment tee(bool front_to_back) {
  Garment g;
  g.pattern.name = "tee";
  g.pattern.panels = {rectangle("top_front", 40, 60, {-20, 100, 10}), rectangle("top_back", 40, 60, {-20, 100, -10}),
                      rectangle("sleeve_lf", 20, 30, {20, 130, 2}), rectangle("sleeve_rf", 20, 30, {-40, 130, 4})};
  for (const Panel& p : g.pattern.panels) g.z[p.name] = p.translation.z();
  g.pattern.stitches = {{{"top_front", 3}, {"sleeve_lf", 1}}, {{"sleeve_lf", 2}, {"top_back", 1}},
                        {{"top_back", 3}, {"sleeve_rf", 1}}};
  if (front_to_back) g.pattern.stitches.push_back({{"top_front", 2}, {"top_back", 2}});
  return g;
}

// The garment as a dataset of one training sample in `root`.
void write_dataset(const Garment& g, const fs::path& root) {
  const fs::path folder = root / "tee_1" / "tee_00000";
  fs::create_directories(folder);
  write_specification(g.pattern, folder / "specification.json");
  TriangleMesh mesh;
  mesh.vertices.resize(4 * long(g.pattern.panels.size()), 3);
  mesh.faces.resize(2 * long(g.pattern.panels.size()), 3);
  std::vector<std::string> labels;
  for (size_t i = 0; i < g.pattern.panels.size(); ++i) {
    const Panel& p = g.pattern.panels[i];
    for (int k = 0; k < 4; ++k) {
      mesh.vertices.row(long(4 * i) + k) =
          (p.translation + Eigen::Vector3d(p.vertices[size_t(k)].x(), p.vertices[size_t(k)].y(), 0)).cast<float>().transpose();
      labels.push_back(p.name);
    }
    const int b = int(4 * i);
    mesh.faces.row(long(2 * i)) << b, b + 1, b + 2;
    mesh.faces.row(long(2 * i) + 1) << b, b + 2, b + 3;
  }
  write_obj(mesh, folder / "tee_00000_sim.obj");
  write_segmentation_labels(labels, folder / "tee_00000_sim_segmentation.txt");
  DatasetSplit split;
  split.train = {"tee_1/tee_00000"};
  write_split(split, root / "split.json");
}

DataOptions options_for(const fs::path& root) {
  DataOptions o;
  o.root = root;
  o.points = 64;  // 512 cached
  o.progress = false;
  o.point_slots = true;
  return o;
}

const PresenceGroups kGroups{{{0, 2}, {3, 5}}};  // the top, the sleeves (default classes)

// The tee sewn front to back, written as a dataset and read with its points' slots.
class Parts : public ::testing::Test {
 protected:
  const Garment g = tee(true);
  const test::ScratchDir root;
  const DataOptions o = options_for(root.path());
  std::vector<TrainingSample> samples;

  void SetUp() override {
    write_dataset(g, root.path());
    samples = load_samples(o, {"tee_1/tee_00000"});
    ASSERT_EQ(samples.size(), 1u);
  }
};

TEST_F(Parts, EveryCachedPointKnowsItsPanel) {
  const TrainingSample& s = samples[0];
  ASSERT_EQ(s.point_slots.size(0), 512);
  const PanelClasses& classes = o.classes;
  std::set<int64_t> seen;
  for (int64_t i = 0; i < 512; ++i) {
    const int64_t slot = s.point_slots[i].item<int64_t>();
    seen.insert(slot);
    ASSERT_GE(slot, 0);
    // The point lies in the plane of the panel of its slot.
    const double z = s.points[i][2].item<double>() + s.centroid.z();
    EXPECT_NEAR(z, g.z.at(classes.name(int(slot))), 1e-3) << i;
  }
  EXPECT_EQ(seen.size(), 4u);
  EXPECT_NEAR(s.area, 2 * 2400 + 2 * 600, 1e-3);
  EXPECT_NEAR(s.slot_area[*classes.index_of("top_back")].item<double>(), 2400, 1e-3);
  EXPECT_NEAR(s.slot_area[*classes.index_of("sleeve_rf")].item<double>(), 600, 1e-3);
  // First moment: area x the panel's centre.
  const int sleeve = *classes.index_of("sleeve_lf");
  EXPECT_NEAR(s.slot_moment[sleeve][0].item<double>(), 600 * 30, 1e-2);
  EXPECT_NEAR(s.slot_moment[sleeve][1].item<double>(), 600 * 145, 1e-2);
  EXPECT_NEAR(s.slot_moment[sleeve][2].item<double>(), 600 * 2, 1e-2);
}

TEST_F(Parts, TakeAwayAComponentWhoseRestIsOnePiece) {
  const TrainingSample& s = samples[0];
  const std::vector<TrainingSample> parts = part_samples(samples, 5, kGroups, o, 3);
  // Only the sleeves may go: the two sleeves alone are neither one piece nor
  // half of the area.
  ASSERT_EQ(parts.size(), 5u);
  const TrainingSample& p = parts[0];
  EXPECT_EQ(p.type, "part:tee-sleeve_lf");
  ASSERT_EQ(p.truth.panels.size(), 2u);
  EXPECT_EQ(p.truth.panels[0].name, "top_front");
  EXPECT_EQ(p.truth.panels[1].name, "top_back");
  ASSERT_EQ(p.truth.stitches.size(), 1u);
  EXPECT_EQ(p.truth.stitches[0].a.panel, "top_front");
  EXPECT_EQ(p.truth.stitches[0].b.panel, "top_back");
  EXPECT_EQ((p.tensors.edge_counts > 0).sum().item<int64_t>(), 2);
  // The frame: the area centroid of the top alone, (0, 130, 0).
  EXPECT_NEAR((p.centroid - Eigen::Vector3d(0, 130, 0)).norm(), 0, 1e-6);
  const int front = *o.classes.index_of("top_front");
  const Eigen::Vector3d shift = s.centroid - p.centroid;  // translations relative to the new frame
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(p.tensors.placement[front][4 + k].item<double>(),
                s.tensors.placement[front][4 + k].item<double>() + shift[k], 1e-6);
  // The cloud: the garment's points on the top, where they were.
  const torch::Tensor on_top = (s.point_slots == 0) | (s.point_slots == 2);
  ASSERT_EQ(p.points.size(0), on_top.sum().item<int64_t>());
  const torch::Tensor expected = s.points.index_select(0, on_top.nonzero().squeeze(1)) +
                                 torch::tensor({float(s.centroid.x()), float(s.centroid.y()), float(s.centroid.z())});
  const torch::Tensor got = p.points + torch::tensor({float(p.centroid.x()), float(p.centroid.y()), float(p.centroid.z())});
  EXPECT_LT((got - expected).abs().max().item<double>(), 1e-3);
  EXPECT_NEAR(p.area, 4800, 1e-3);
  EXPECT_EQ(p.slot_area[*o.classes.index_of("sleeve_lf")].item<double>(), 0);

  // The top must keep half of the area, and be one piece without the sleeves.
  EXPECT_TRUE(part_samples(samples, 5, kGroups, o, 3, 0.9).empty());
  const Garment apart = tee(false);
  const test::ScratchDir root_apart;
  write_dataset(apart, root_apart.path());
  const DataOptions o_apart = options_for(root_apart.path());
  EXPECT_TRUE(part_samples(load_samples(o_apart, {"tee_1/tee_00000"}), 5, kGroups, o_apart, 3).empty());
  // Samples read without their points' slots have no parts.
  DataOptions plain = o;
  plain.point_slots = false;
  EXPECT_TRUE(part_samples(load_samples(plain, {"tee_1/tee_00000"}), 5, kGroups, plain, 3).empty());
}

}  // namespace
}  // namespace nt::nn
