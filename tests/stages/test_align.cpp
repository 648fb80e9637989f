// SPDX-License-Identifier: BSD-3-Clause
// pcl.align: a scan turned, rescaled and moved comes back to the same place.
#include "../pipeline/fake_stages.hpp"

#include "garment/mesh_io.hpp"
#include "garment/mesh_sampling.hpp"
#include "pipeline/config.hpp"
#include "pipeline/pipeline.hpp"
#include "stages/builtin.hpp"
#include "scan/scan_io.hpp"
#include "garment/alignment.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>

namespace fs = std::filesystem;

namespace nt {
namespace {

const fs::path data = NT_TEST_DATA_DIR;

const fs::path examples = fs::path(NT_TEST_DATA_DIR) / "../../examples";

// Scans made by the generator: garments in the training frame.
Eigen::MatrixX3d example(const std::string& type) {
  return read_obj(examples / type / (type + "_scan.obj")).vertices.cast<double>();
}

Eigen::MatrixX3d apply(const Eigen::Affine3d& t, const Eigen::MatrixX3d& p) {
  return (p * t.linear().transpose()).rowwise() + t.translation().transpose();
}

double largest_gap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).rowwise().norm().maxCoeff(); }

// A scanner's frame: Z up, in metres, somewhere on the turntable and off the
// floor: offsets on every axis.
Eigen::Affine3d scanner_frame() {
  return Eigen::Translation3d(2.0, 3.0, 0.5) * Eigen::Scaling(0.01) *
         Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());  // y -> z
}

TEST(Align, UndoesAKnownTurnScaleAndShiftOnEveryAxis) {
  const Eigen::MatrixX3d original = example("pants_straight_sides");
  AlignOptions plain;
  plain.units = "cm";
  const Eigen::MatrixX3d reference = apply(estimate_alignment(original, plain).to_training, original);
  // The vertices' centroid at the origin (no faces given: the mean of the points).
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(reference.col(axis).mean(), 0.0, 1e-9);

  const Eigen::MatrixX3d scanned = apply(scanner_frame(), original);
  AlignOptions o;
  o.up = "+z";
  o.front = "-y";  // the turn about x took +z (the front) to -y
  const Alignment a = estimate_alignment(scanned, o);
  EXPECT_DOUBLE_EQ(a.scale, 100);
  ASSERT_EQ(a.notes.size(), 1u);
  EXPECT_NE(a.notes[0].find("metres"), std::string::npos);
  EXPECT_LT(largest_gap(apply(a.to_training, scanned), reference), 1e-6);

  // And back: the networks' frame to the scanner's, in cm (no unit change).
  const Eigen::Isometry3d back = input_motion_cm(a.to_training);
  EXPECT_LT(largest_gap(apply(Eigen::Affine3d(back.matrix()), reference), scanned * 100), 1e-6);
}

TEST(Align, AMeshIsCentredOnItsAreaCentroid) {
  const TriangleMesh mesh = read_obj(examples / "tee" / "tee_scan.obj");
  AlignOptions o;
  o.units = "cm";
  const Eigen::Vector3d centroid = area_centroid(mesh);
  const Alignment a = estimate_alignment(mesh.vertices.cast<double>(), o, centroid);
  EXPECT_LT((a.to_training * centroid).norm(), 1e-9);
  // Not the vertex mean: the scan's tessellation is not uniform.
  EXPECT_GT((Eigen::Vector3d(mesh.vertices.cast<double>().colwise().mean().transpose()) - centroid).norm(), 1e-3);
}

TEST(Align, EstimatesUpAndFrontOfATiltedZUpScan) {
  // A long garment: "auto" takes the longer axis for up, which a tee with its
  // sleeves out would not satisfy (documented on the option).
  const Eigen::MatrixX3d original = example("dress_sleeveless");
  AlignOptions both_auto;
  both_auto.up = "auto";
  both_auto.front = "auto";
  both_auto.center = "xyz";
  const Eigen::MatrixX3d reference = apply(estimate_alignment(original, both_auto).to_training, original);
  // Z up and turned 20 degrees about the vertical: the garment faces between -y and +x.
  const Eigen::Affine3d scan(Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Alignment a = estimate_alignment(apply(scan, original), both_auto);
  const Eigen::MatrixX3d back = apply(a.to_training, apply(scan, original));
  EXPECT_LT(largest_gap(back, reference), 1e-3);
  // The dress itself faces +z in the training frame: the estimate points there too.
  const Eigen::Matrix3d total = a.to_training.linear() * scan.linear();
  EXPECT_GT(total(2, 2), 0.99);
  EXPECT_GT(total(1, 1), 0.99);
  EXPECT_EQ(a.notes.size(), 2u);  // both guesses are reported
}

TEST(Align, RejectsParallelAxesAndTooFewPoints) {
  AlignOptions o;
  o.up = "+z";
  o.front = "-z";
  EXPECT_THROW(estimate_alignment(example("tee"), o), std::invalid_argument);
  EXPECT_THROW(estimate_alignment(Eigen::MatrixX3d::Zero(2, 3), AlignOptions{}), std::invalid_argument);
  EXPECT_THROW(axis_direction("up"), std::invalid_argument);
}

TEST(Align, PointsAllAtOnePlaceAreNoGarment) {
  const Eigen::MatrixX3d same = Eigen::MatrixX3d::Constant(50, 3, 12.5);
  try {
    estimate_alignment(same, AlignOptions{});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "the points span 0 cm (bounding box diagonal): they lie at one place, which is no garment");
  }
  Eigen::MatrixX3d tiny = same;
  tiny(0, 0) += 0.5;  // half a cm (the unit guessed as cm: too small for mm)
  AlignOptions cm;
  cm.units = "cm";
  cm.up = "+y";
  cm.front = "+z";
  EXPECT_THROW(estimate_alignment(tiny, cm), std::invalid_argument);
  tiny(0, 0) += 1.0;
  EXPECT_NO_THROW(estimate_alignment(tiny, cm));
}

TEST(Align, StageMovesTheMeshAndRecordsTheTransform) {
  link_builtin_stages();
  const Pipeline p = Pipeline::from_config(
      parse_yaml(
          "pipeline:\n  - stage: io.load_scan\n    with: {units: m}\n  - stage: pcl.align\n    with: {units: keep}\n"
          "  - stage: pcl.resample\n    with: {points: 200}\n",
          "test.yaml", data.string()),
      {}, Data::None);
  Packet packet;
  packet.id = "skirt";
  packet.source = examples / "skirt_4_panels/skirt_4_panels_scan.obj";
  packet.output_dir = test::temp_dir("align");
  p.run(packet);
  ASSERT_TRUE(packet.to_training.has_value());
  const Eigen::Affine3d t(*packet.to_training);
  EXPECT_LT(area_centroid(*packet.mesh).norm(), 1e-3);
  // The recorded transform takes the loaded (cm) vertices to the aligned ones.
  const Eigen::MatrixX3d loaded = example("skirt_4_panels") * 100;  // units: m
  EXPECT_LT(largest_gap(apply(t, loaded), packet.mesh->vertices.cast<double>()), 0.05);
  EXPECT_EQ(packet.cloud->size(), 200u);

  const std::string bad = "pipeline:\n  - stage: io.load_scan\n  - stage: pcl.align\n    with: {up: +y, front: -y}\n";
  try {
    Pipeline::from_config(parse_yaml(bad, "test.yaml", data.string()), {}, Data::None);
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("up (+y) and front (-y) are the same axis"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nt
