// SPDX-License-Identifier: BSD-3-Clause
// nn.place_by_points: each panel moves towards where its class's points are,
// with a model folder's point segmenter.
#include "../nn/nn_test_support.hpp"
#include "../pipeline/fake_stages.hpp"

#include "garment/placement.hpp"
#include "nn/model_file.hpp"
#include "scan/scan_io.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace nt {
namespace {

// A model folder with a small shape model and a segmenter that puts every
// point on top_front (its logits are its bias alone), whose offset is the
// constant (0, -5, 2); `with_segmenter` false leaves segmentation/ out.
fs::path model_folder(const std::string& name, bool with_segmenter = true) {
  const fs::path dir = test::temp_dir(name);
  torch::manual_seed(2);
  nn::NeuralTailor shape(test::small_neuraltailor());
  nn::ShapeModelInfo info;
  nn::save_model(dir / "shape", shape, info);
  if (!with_segmenter) return dir;
  nn::PointSegmenterOptions o;
  o.features = shape->options().encoder.out_features();
  o.hidden = 4;
  o.panel_classes = info.classes.size();
  nn::PointSegmenter segmenter(o);
  {
    torch::NoGradGuard no_grad;
    for (auto& p : segmenter->named_parameters()) {
      p.value().zero_();
      if (p.key() == "out.bias") p.value()[*info.classes.index_of("top_front")] = 50;
    }
  }
  nn::PointSegmenterInfo s;
  for (int p = 0; p < info.classes.size(); ++p) s.classes.push_back(info.classes.name(p));
  nn::OffsetMatrix offset = nn::OffsetMatrix::Zero();
  offset.col(5) << 0, -5, 2;
  s.offsets["top_front"] = offset;
  s.offsets["top_back"] = offset;
  nn::save_model(dir / "segmentation", segmenter, s);
  return dir;
}

Packet packet_with_points() {
  Packet p;
  p.id = "three_panels";
  Eigen::MatrixX3f points(500, 3);
  for (int i = 0; i < 500; ++i) points.row(i) << float(i % 20) - 10, float(i % 7) * 3 + 90, float(i % 11) - 5;
  p.cloud = make_cloud(points);
  p.pattern = test::three_panel_pattern();
  return p;
}

std::string stage(const fs::path& model, double weight) {
  return "pipeline:\n  - stage: nn.place_by_points\n    with: {model: " + model.string() +
         ", weight: " + std::to_string(weight) + "}\n";
}

TEST(PlaceByPoints, APanelMovesByTheWeightTowardsWhereItsClassPointsPutIt) {
  const fs::path model = model_folder("place_by_points_model");
  Packet half = packet_with_points(), whole = packet_with_points();
  const Pattern before = *half.pattern;
  test::pipeline_of(stage(model, 0.5), ".", Data::Cloud | Data::Panels).run(half);
  test::pipeline_of(stage(model, 1.0), ".", Data::Cloud | Data::Panels).run(whole);
  // Every point is on top_front: its centroid is the cloud's mean, and the
  // middle of the front's box (20, 30) lands at that mean plus R (0, -5, 2).
  const Eigen::Vector3d mean = cloud_points(*whole.cloud).cast<double>().colwise().mean().transpose();
  const Panel& front = whole.pattern->panels[0];
  const Eigen::Matrix3d r = panel_rotation(front);
  EXPECT_LT((r * Eigen::Vector3d(20, 30, 0) + front.translation - (mean + r * Eigen::Vector3d(0, -5, 2))).norm(), 1e-3);
  EXPECT_LT((half.pattern->panels[0].translation - 0.5 * (before.panels[0].translation + front.translation)).norm(),
            1e-3);
  // top_back holds no points, sleeve_lf has no offset: both stay; the shapes do not change.
  for (const Packet* p : {&half, &whole}) {
    EXPECT_EQ(p->pattern->panels[1].translation, before.panels[1].translation);
    EXPECT_EQ(p->pattern->panels[2].translation, before.panels[2].translation);
    EXPECT_EQ(p->pattern->panels[0].vertices, before.panels[0].vertices);
    EXPECT_EQ(p->pattern->panels[0].rotation_deg, before.panels[0].rotation_deg);
  }
  Packet none = packet_with_points();
  test::pipeline_of(stage(model, 0.0), ".", Data::Cloud | Data::Panels).run(none);
  EXPECT_EQ(none.pattern->panels[0].translation, before.panels[0].translation);
}

TEST(PlaceByPoints, AModelWithoutASegmenterIsAClearErrorUnlessTheWeightIsZero) {
  const fs::path model = model_folder("place_by_points_plain", false);
  try {
    test::pipeline_of(stage(model, 0.5), ".", Data::Cloud | Data::Panels);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((model / "segmentation").string() + ": missing"), std::string::npos) << what;
    EXPECT_NE(what.find("neuraltailor segment " + model.string()), std::string::npos) << what;
  }
  // At weight 0 the stage keeps the network's translations and needs no segmenter.
  Packet packet = packet_with_points();
  const Pattern before = *packet.pattern;
  test::pipeline_of(stage(model, 0.0), ".", Data::Cloud | Data::Panels).run(packet);
  for (size_t i = 0; i < before.panels.size(); ++i)
    EXPECT_EQ(packet.pattern->panels[i].translation, before.panels[i].translation);
}

TEST(PlaceByPoints, ASegmenterOfAnotherShapeModelIsRefused) {
  const fs::path model = model_folder("place_by_points_other");
  nn::LoadedPointSegmenter s = nn::load_point_segmenter(model / "segmentation");
  s.info.classes[3] = "renamed";
  nn::save_model(model / "segmentation", s.model, s.info);
  try {
    test::pipeline_of(stage(model, 0.5), ".", Data::Cloud | Data::Panels);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("trained for another shape model"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nt
