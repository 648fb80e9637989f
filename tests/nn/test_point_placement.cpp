// SPDX-License-Identifier: BSD-3-Clause
// The point segmenter and panel placement from the points of each class.
#include "garment/placement.hpp"
#include "nn/model_file.hpp"
#include "nn/point_placement.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>


namespace nt::nn {
namespace {

constexpr double kTight = 1e-9;

TEST(PointPlacement, CentroidsSpreadAndMassFollowTheProbabilities) {
  Eigen::MatrixX3d points(4, 3);
  points << 0, 0, 0,  //
      2, 0, 0,        //
      0, 4, 0,        //
      10, 10, 10;
  Eigen::MatrixXd probabilities(4, 2);
  probabilities << 1, 0,  //
      1, 0,               //
      0.5, 0.5,           //
      0, 1;
  const PointCentroids c = point_centroids(points, probabilities);
  EXPECT_NEAR(c.mass(0), 2.5, kTight);
  EXPECT_NEAR(c.mass(1), 1.5, kTight);
  // Class 0: (0,0,0), (2,0,0) and half of (0,4,0): mean (0.8, 0.8, 0).
  EXPECT_NEAR(c.centroid(0, 0), 0.8, kTight);
  EXPECT_NEAR(c.centroid(0, 1), 0.8, kTight);
  EXPECT_NEAR(c.centroid(0, 2), 0.0, kTight);
  // Its spread in x: sqrt((0 + 4 + 0) / 2.5 - 0.8^2) = sqrt(0.96); in y: sqrt(8 / 2.5 - 0.64) = 1.6.
  EXPECT_NEAR(c.spread(0, 0), std::sqrt(0.96), kTight);
  EXPECT_NEAR(c.spread(0, 1), 1.6, kTight);
  EXPECT_NEAR(c.spread(0, 2), 0.0, kTight);
  // Class 1: half of (0,4,0) and (10,10,10): mean ((0 + 10) / 1.5, (2 + 10) / 1.5, 10 / 1.5).
  EXPECT_NEAR(c.centroid(1, 0), 10 / 1.5, kTight);
  EXPECT_NEAR(c.centroid(1, 1), 12 / 1.5, kTight);
  EXPECT_THROW(point_centroids(points, Eigen::MatrixXd::Ones(3, 2)), std::invalid_argument);
}

// A class's points at a known place relative to each panel: the fitted offset
// puts the panels back exactly where they were, whatever their rotation.
TEST(PointPlacement, AFittedOffsetPutsPanelsBackWhereTheirPointsSay) {
  const Pattern pattern = test::three_panel_pattern();
  OffsetMatrix truth = OffsetMatrix::Zero();
  truth.col(0) << 0.1, 0, 0;      // x grows with the width
  truth.col(1) << 0, -0.2, 0.05;  // y and z with the height
  truth.col(3) << 0, 0.5, 0;      // y with the points' vertical spread
  truth.col(5) << 1.5, -2, -3;    // and a constant
  std::vector<std::pair<OffsetTerms, Eigen::Vector3d>> pairs;
  std::vector<Panel> panels;
  std::vector<PointCentroids> clouds;
  for (int k = 0; k < 12; ++k) {
    Panel p = pattern.panels[size_t(k % 3)];
    const double scale = 0.7 + 0.05 * k;
    for (Eigen::Vector2d& v : p.vertices) v *= scale;
    p.rotation_deg += Eigen::Vector3d(3.0 * k, -7.0 * k, 2.0 * k);
    p.translation += Eigen::Vector3d(k, -k, 0.5 * k);
    PointCentroids c;
    c.spread = Eigen::MatrixX3d(1, 3);
    c.spread << 4 + (k * k) % 5, 10 + (7 * k) % 6, 2 + k % 4;  // no term a mix of the others
    c.mass = Eigen::VectorXd::Constant(1, 100);
    // Where the class's points are, given the panel: s = R [m, 0] + T - R d.
    const Eigen::Matrix3d r = panel_rotation(p);
    const Eigen::Vector3d d = truth * offset_terms(p, c.spread.row(0).transpose());
    Eigen::Vector2d low = p.vertices[0], high = low;
    for (const Eigen::Vector2d& v : p.vertices) low = low.cwiseMin(v), high = high.cwiseMax(v);
    const Eigen::Vector3d middle(0.5 * (low.x() + high.x()), 0.5 * (low.y() + high.y()), 0);
    c.centroid = (r * middle + p.translation - r * d).transpose();
    EXPECT_LT((placement_offset(p, c.centroid.row(0).transpose()) - d).norm(), 1e-9);
    pairs.emplace_back(offset_terms(p, c.spread.row(0).transpose()), d);
    panels.push_back(p);
    clouds.push_back(c);
  }
  const OffsetMatrix fitted = fit_offset(pairs, 0.0);
  EXPECT_LT((fitted - truth).cwiseAbs().maxCoeff(), 1e-6) << fitted;
  for (size_t k = 0; k < panels.size(); ++k) {
    Panel moved = panels[k];
    moved.translation = Eigen::Vector3d(500, -500, 500);  // only its shape and rotation count
    EXPECT_LT((translation_from_points(moved, clouds[k], 0, fitted) - panels[k].translation).norm(), 1e-6) << k;
  }
}

// With panels all of one size, the damped fit is their mean offset.
TEST(PointPlacement, DampingGivesTheMeanOffsetOfSameSizedPanels) {
  OffsetTerms x;
  x << 40, 60, 5, 12, 3, 1;
  const std::vector<std::pair<OffsetTerms, Eigen::Vector3d>> pairs{
      {x, {1, 2, 3}}, {x, {3, 2, 1}}, {x, {2, -1, 2}}};
  const Eigen::Vector3d predicted = fit_offset(pairs) * x;
  EXPECT_NEAR(predicted.x(), 2, 1e-3);
  EXPECT_NEAR(predicted.y(), 1, 1e-3);
  EXPECT_NEAR(predicted.z(), 2, 1e-3);
  EXPECT_THROW(fit_offset({}), std::invalid_argument);
}

TEST(PointPlacement, PanelsMoveByTheWeightWhereTheirClassHoldsPointsAndHasAnOffset) {
  const PanelClasses classes = PanelClasses::defaults();
  Pattern pattern = test::three_panel_pattern();  // top_front, top_back, sleeve_lf
  const int front = *classes.index_of("top_front"), back = *classes.index_of("top_back"),
            sleeve = *classes.index_of("sleeve_lf");
  PointCentroids c;
  c.centroid = Eigen::MatrixX3d::Zero(classes.size(), 3);
  c.spread = Eigen::MatrixX3d::Zero(classes.size(), 3);
  c.mass = Eigen::VectorXd::Zero(classes.size());
  c.centroid.row(front) << 1, 100, 12;
  c.mass(front) = 50;
  c.centroid.row(back) << 0, 95, -10;
  c.mass(back) = kMinPointMass - 0.5;  // too few points: stays
  c.centroid.row(sleeve) << 40, 120, 0;
  c.mass(sleeve) = 30;                 // no offset for its class: stays
  OffsetMatrix offset = OffsetMatrix::Zero();
  offset.col(5) << 0, -5, 2;
  const std::map<std::string, OffsetMatrix> offsets{{"top_front", offset}, {"top_back", offset}};
  const Pattern before = pattern;
  const Eigen::Vector3d by_points = translation_from_points(pattern.panels[0], c, front, offset);
  EXPECT_EQ(place_by_points(pattern, classes, c, offsets, 0.25), 1);
  EXPECT_LT((pattern.panels[0].translation - (0.75 * before.panels[0].translation + 0.25 * by_points)).norm(), 1e-9);
  EXPECT_EQ(pattern.panels[1].translation, before.panels[1].translation);
  EXPECT_EQ(pattern.panels[2].translation, before.panels[2].translation);
  // By the points alone: the middle of the front's box lies at the centroid plus R d.
  place_by_points(pattern, classes, c, offsets, 1.0);
  EXPECT_LT((pattern.panels[0].translation - by_points).norm(), 1e-9);
  const Eigen::Matrix3d r = panel_rotation(pattern.panels[0]);
  const Eigen::Vector3d middle = r * Eigen::Vector3d(20, 30, 0) + pattern.panels[0].translation;
  EXPECT_LT((middle - (c.centroid.row(front).transpose() + r * Eigen::Vector3d(0, -5, 2))).norm(), 1e-9);
}

TEST(PointPlacement, TheSegmenterReloadsToIdenticalOutputsAndBadOffsetsAreNamed) {
  torch::manual_seed(5);
  test::ScratchDir dir;
  PointSegmenterOptions o;
  o.features = 15;
  o.hidden = 8;
  o.panel_classes = 3;
  o.garment_context = true;
  PointSegmenter model(o);
  PointSegmenterInfo info;
  info.classes = {"a", "b", "c"};
  OffsetMatrix m = OffsetMatrix::Zero();
  m(1, 5) = -4.5;
  m(0, 0) = 0.25;
  info.offsets["b"] = m;
  info.training_json = R"({"epochs": 2})";
  save_model(dir.path() / "s", model, info);
  EXPECT_EQ(model_architecture(dir.path() / "s"), "point_segmenter");
  LoadedPointSegmenter loaded = load_point_segmenter(dir.path() / "s");
  EXPECT_EQ(loaded.info.classes, info.classes);
  ASSERT_EQ(loaded.info.offsets.count("b"), 1u);
  EXPECT_EQ(loaded.info.offsets.at("b"), m);
  EXPECT_TRUE(loaded.model->options().garment_context);
  const torch::Tensor x = torch::randn({2, 20, 15});
  EXPECT_TRUE(torch::equal(model->forward(x), loaded.model->forward(x)));
  EXPECT_EQ(model->forward(x).sizes(), (std::vector<int64_t>{2, 20, 3}));

  auto error_after = [&](const std::string& from, const std::string& to) {
    save_model(dir.path() / "s", model, info);
    test::edit_description(dir.path() / "s", from, to);
    try {
      load_point_segmenter(dir.path() / "s");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_after("\"b\": [", "\"d\": [").find("offsets.d: not one of panel_classes"), std::string::npos);
  EXPECT_NE(error_after("-4.5", "\"x\"").find("offsets.b[11]: expected a finite number"), std::string::npos);
  EXPECT_NE(error_after("-4.5", "-4500").find("offsets.b[11]: must lie within"), std::string::npos);
  EXPECT_NE(error_after("\"c\"\n", "\"c\", \"e\"\n").find("4 names for sizes.panel_classes 3"), std::string::npos);
  EXPECT_THROW(load_neuraltailor(dir.path() / "s"), std::runtime_error);
}

// Garments whose points lie on class 0 where x < 0 and on class 1 where x > 0:
// the segmenter learns it (half of the points would be right by chance), and
// the offsets put each truth panel's box middle at its side's centroid.
TEST(PointPlacement, TheSegmenterLearnsWhichClassEachPointLiesOn) {
  test::use_two_threads();
  torch::manual_seed(3);
  const PanelClasses classes = PanelClasses::defaults();
  ShapeModelInfo info;
  ShapeModel shape{NeuralTailor(test::small_neuraltailor())};
  shape.module().eval();
  std::vector<TrainingSample> samples;
  for (int g = 0; g < 12; ++g) {
    TrainingSample s;
    s.id = "g" + std::to_string(g);
    s.points = torch::rand({256, 3}) * 20 - 10;
    s.points.select(1, 0) *= 2;
    s.point_slots = (s.points.select(1, 0) > 0).to(torch::kInt64);
    s.centroid = Eigen::Vector3d(0, 100, 0);
    // A panel on each side, its box middle at the side's centroid plus (0, 0, 2).
    for (int side = 0; side < 2; ++side) {
      Panel p;
      p.name = classes.name(side);
      p.vertices = {{0, 0}, {20, 0}, {20, 20}, {0, 20}};
      for (int i = 0; i < 4; ++i) p.edges.push_back({i, (i + 1) % 4, false, Eigen::Vector2d::Zero()});
      const torch::Tensor mine = s.points.index_select(0, (s.point_slots == side).nonzero().squeeze(1));
      const torch::Tensor mean = mine.mean(0).to(torch::kFloat64);
      p.translation = Eigen::Vector3d(mean[0].item<double>() - 10, mean[1].item<double>() - 10,
                                      mean[2].item<double>() + 2) +
                      s.centroid;
      s.truth.panels.push_back(p);
    }
    samples.push_back(s);
  }
  const std::vector<TrainingSample> training(samples.begin(), samples.begin() + 8),
      validation(samples.begin() + 8, samples.end());
  SegmenterTraining options;
  options.epochs = 40;
  options.batch = 4;
  options.hidden = 16;
  options.jitter_cm = 0;
  int lines = 0;
  const TrainedSegmenter trained = train_point_segmenter(shape, info, training, validation, 128, options,
                                                         [&](const std::string&) { ++lines; });
  EXPECT_EQ(lines, options.epochs);
  EXPECT_GT(trained.validation_accuracy, 0.9);
  EXPECT_NEAR(segmentation_accuracy(shape, info, trained.model, validation, 128), trained.validation_accuracy, 1e-12);
  EXPECT_EQ(trained.info.classes.size(), size_t(classes.size()));
  ASSERT_EQ(trained.info.offsets.size(), 2u);
  // A square whose box middle lies at its points' centroid plus (0, 0, 2): d = (., ., 2).
  for (const auto& [name, m] : trained.info.offsets) {
    OffsetTerms x;
    x << 20, 20, 5, 5, 5, 1;
    const Eigen::Vector3d d = m * x;
    EXPECT_NEAR(d.z(), 2, 0.6) << name;
  }
  std::vector<TrainingSample> unlabelled = training;
  unlabelled[2].point_slots = torch::Tensor();
  EXPECT_THROW(train_point_segmenter(shape, info, unlabelled, validation, 128, options), std::invalid_argument);
}

}  // namespace
}  // namespace nt::nn
