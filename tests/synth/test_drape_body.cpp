// SPDX-License-Identifier: BSD-3-Clause
#include "test_drape_support.hpp"

#include "garment/errors.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace nt::synth {
namespace {

using test::default_body;
using test::default_landmarks;

TEST(DrapeBody, LoadsTheMakeHumanBodyInCentimetres) {
  const Body& body = default_body();
  EXPECT_EQ(body.vertices.rows(), 13380);  // the MakeHuman base mesh without helpers
  EXPECT_EQ(body.faces.rows(), 26756);
  const auto b = bounds(body.vertices);
  EXPECT_NEAR(b(0, 1), 0.0, 1e-9);  // stands on Y = 0
  EXPECT_GT(b(1, 1), 150);
  EXPECT_LT(b(1, 1), 200);
  EXPECT_NEAR(b(0, 0), -b(1, 0), 1e-6);  // centred in X
  ASSERT_EQ(body.skipped_meshes.size(), 1u);
  EXPECT_NE(body.skipped_meshes[0].find("eyes"), std::string::npos);
}

TEST(DrapeBody, HeadIsUpAndFaceAndToesPointToPlusZ) {
  const Body& body = default_body();
  double head_z = -1e9, back_of_head = 1e9, toe_z = -1e9, heel_z = 1e9;
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    const double y = body.vertices(v, 1), z = body.vertices(v, 2);
    if (y > 150) head_z = std::max(head_z, z), back_of_head = std::min(back_of_head, z);
    if (y < 3) toe_z = std::max(toe_z, z), heel_z = std::min(heel_z, z);
  }
  const Landmarks& lm = default_landmarks();
  // Nose and toes are far in front of the head's and the foot's back.
  EXPECT_GT(head_z - lm.neck_base.z(), 8);
  EXPECT_LT(back_of_head - lm.neck_base.z(), -5);
  EXPECT_GT(toe_z - lm.ankle_left.z(), 2 * (lm.ankle_left.z() - heel_z));
  EXPECT_GT(lm.head_top, lm.neck_base.y() + 15);
}

TEST(DrapeBody, IsLeftRightSymmetricAndLeftIsPlusX) {
  const Body& body = default_body();
  // Every 50th vertex mirrored across X = 0 lands on (or next to) another vertex.
  double worst = 0;
  for (Eigen::Index v = 0; v < body.vertices.rows(); v += 50) {
    Eigen::RowVector3d m = body.vertices.row(v);
    m.x() = -m.x();
    worst = std::max(worst, (body.vertices.rowwise() - m).rowwise().squaredNorm().minCoeff());
  }
  EXPECT_LT(std::sqrt(worst), 0.05);
  const Landmarks& lm = default_landmarks();
  for (const auto& p : {lm.shoulder_left, lm.armpit_left, lm.elbow_left, lm.wrist_left, lm.knee_left, lm.ankle_left})
    EXPECT_GT(p.x(), 5);
  EXPECT_GT(lm.arm_direction_left.x(), 0.3);
  EXPECT_LT(lm.arm_direction_left.y(), -0.3);
  EXPECT_NEAR(lm.arm_direction_left.norm(), 1, 1e-9);
}

TEST(DrapeBody, LandmarksAreInAnatomicalOrder) {
  const Landmarks& lm = default_landmarks();
  const double heights[] = {lm.ankle_height,  lm.knee_height, lm.crotch_height,   lm.hip_height,
                            lm.waist_height,  lm.bust_height, lm.armpit_left.y(), lm.shoulder_left.y(),
                            lm.neck_base.y(), lm.head_top};
  for (std::size_t i = 0; i + 1 < std::size(heights); ++i) EXPECT_LT(heights[i], heights[i + 1]) << "at " << i;
  EXPECT_LT(lm.waist_width, lm.hip_width);
  EXPECT_LT(lm.waist_width, lm.bust_width);
  EXPECT_GT(lm.shoulder_left.x(), lm.armpit_left.x());
  EXPECT_GT(lm.wrist_left.x(), lm.elbow_left.x());
  EXPECT_GT(lm.elbow_left.x(), lm.shoulder_left.x());
  EXPECT_GT(lm.elbow_left.y(), lm.wrist_left.y());
  // Proportions of an adult: crotch near half the height, waist circumference 55-110 cm.
  EXPECT_NEAR(lm.crotch_height / lm.head_top, 0.47, 0.05);
  EXPECT_GT(lm.waist_width, 20);
  EXPECT_LT(lm.waist_width, 40);
}

TEST(DrapeBody, LandmarksRoundTripThroughJson) {
  const Landmarks& lm = default_landmarks();
  const auto file = test::cache_dir() / "landmarks_round_trip.json";
  std::filesystem::create_directories(test::cache_dir());
  write_landmarks(lm, file);
  const Landmarks back = read_landmarks(file);
  EXPECT_NEAR((back.shoulder_left - lm.shoulder_left).norm(), 0, 2e-3);
  EXPECT_NEAR(back.hip_width, lm.hip_width, 1e-3);
  EXPECT_NEAR(back.waist_center_z, lm.waist_center_z, 1e-3);
}

TEST(DrapeBody, ReadingLandmarksNamesAnUnknownKey) {
  const auto file = test::cache_dir() / "landmarks_bad.json";
  std::filesystem::create_directories(test::cache_dir());
  std::ofstream(file) << "{\"units\": \"cm\", \"hip_hieght\": 90}\n";
  try {
    read_landmarks(file);
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("hip_hieght"), std::string::npos) << e.what();
  }
}

TEST(DrapeBody, ShippedLandmarksMatchTheDefaultBody) {
  const Landmarks shipped = read_landmarks(std::filesystem::path(NT_SOURCE_DIR) / "configs/synth/body_landmarks.json");
  const Landmarks& lm = default_landmarks();
  EXPECT_NEAR((shipped.neck_base - lm.neck_base).norm(), 0, 0.01);
  EXPECT_NEAR(shipped.waist_height, lm.waist_height, 0.01);
  EXPECT_NEAR(shipped.bust_width, lm.bust_width, 0.01);
}

TEST(DrapeBody, MissingFileIsAFileError) { EXPECT_THROW(load_body("/nonexistent/body.zae"), FileError); }

}  // namespace
}  // namespace nt::synth
