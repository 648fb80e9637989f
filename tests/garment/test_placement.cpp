// SPDX-License-Identifier: BSD-3-Clause
#include "garment/placement.hpp"

#include "test_support.hpp"

#include <cmath>

namespace nt {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(Placement, EulerOrderIsRzRyRx) {
  // Rx(90) takes +Y to +Z, Ry(90) takes +Z to +X: R * Y = X only for Rz * Ry * Rx.
  const Eigen::Matrix3d r = rotation_from_euler_deg({90, 90, 0});
  EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  // Rz(90) takes +X to +Y.
  EXPECT_TRUE(
      (rotation_from_euler_deg({0, 0, 90}) * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(50 * kDeg, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(-40 * kDeg, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_TRUE(rotation_from_euler_deg({30, -40, 50}).isApprox(expected, 1e-12));
}

TEST(Placement, EulerMatrixRoundTripIncludingGimbalLock) {
  const Eigen::Vector3d cases[] = {{0, 0, 0},     {30, -40, 50},  {170, 10, -120}, {-179, 89.9, 1},
                                   {30, 90, 45},  {10, -90, 20},  {0, 90, 0},      {-60, -90, 0},
                                   {180, 0, 180}, {45, 180, -30}, {0, 180, 0}};
  for (const Eigen::Vector3d& angles : cases) {
    const Eigen::Matrix3d r = rotation_from_euler_deg(angles);
    const Eigen::Vector3d back = euler_deg_from_rotation(r);
    EXPECT_TRUE(rotation_from_euler_deg(back).isApprox(r, 1e-9)) << angles.transpose() << " -> " << back.transpose();
    EXPECT_LE(std::abs(back.y()), 90.0);
  }
  // Without gimbal lock the angles themselves come back.
  EXPECT_TRUE(
      euler_deg_from_rotation(rotation_from_euler_deg({30, -40, 50})).isApprox(Eigen::Vector3d(30, -40, 50), 1e-9));
  // At lock, z is 0 and x carries the combined angle: Rz(45) Ry(90) Rx(30) = Ry(90) Rx(-15).
  const Eigen::Vector3d locked = euler_deg_from_rotation(rotation_from_euler_deg({30, 90, 45}));
  EXPECT_NEAR(locked.x(), -15, 1e-6);
  EXPECT_NEAR(locked.y(), 90, 1e-6);
  EXPECT_EQ(locked.z(), 0);
}

TEST(Placement, QuaternionAgreesWithMatrix) {
  const Eigen::Vector3d angles(20, -35, 110);
  const Eigen::Quaterniond q = quaternion_from_euler_deg(angles);
  EXPECT_TRUE(q.toRotationMatrix().isApprox(rotation_from_euler_deg(angles), 1e-12));
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  EXPECT_TRUE(euler_deg_from_quaternion(q).isApprox(angles, 1e-9));

  // 90 degrees about Z: (x, y, z, w) = (0, 0, sin 45, cos 45), scalar last.
  const Eigen::Vector4d xyzw = quaternion_xyzw(quaternion_from_euler_deg({0, 0, 90}));
  EXPECT_TRUE(xyzw.isApprox(Eigen::Vector4d(0, 0, std::sqrt(0.5), std::sqrt(0.5)), 1e-12));

  // 200 degrees about Z has w = cos 100 < 0: the sign is flipped so w >= 0.
  const Eigen::Quaterniond q200 = quaternion_from_euler_deg({0, 0, 200});
  EXPECT_GE(q200.w(), 0);
  EXPECT_NEAR(q200.z(), -std::sin(100 * kDeg), 1e-12);

  // Unnormalized network output.
  const Eigen::Quaterniond from = quaternion_from_xyzw({0, 0, 2, 2});
  EXPECT_TRUE(from.toRotationMatrix().isApprox(rotation_from_euler_deg({0, 0, 90}), 1e-12));
  EXPECT_THROW(quaternion_from_xyzw(Eigen::Vector4d::Zero()), std::invalid_argument);
}

TEST(Placement, ToWorldRotatesThenTranslates) {
  Panel p = test::rectangle("p", 40, 60);
  p.rotation_deg = {0, 90, 0};  // panel x -> world -z
  p.translation = {5, 10, 15};
  EXPECT_TRUE(to_world(p, {20, 60}).isApprox(Eigen::Vector3d(5, 70, -5), 1e-12));
}

TEST(Placement, UniversalTranslationOfHandComputedPlacements) {
  // Box 40 x 60: midpoints bottom (20, 0), right (40, 30), top (20, 60), left (0, 30).
  Panel p = test::rectangle("p", 40, 60);
  p.rotation_deg = {0, 90, 0};  // world Y = panel y: the top midpoint is highest
  p.translation = {5, 10, 15};
  EXPECT_EQ(universal_anchor(p), Eigen::Vector2d(20, 60));
  EXPECT_TRUE(universal_translation(p).isApprox(Eigen::Vector3d(5, 70, -5), 1e-12));

  p.rotation_deg = {0, 0, 90};  // (x, y) -> (-y, x): world Y = panel x, the right midpoint
  p.translation = {1, 2, 3};
  EXPECT_EQ(universal_anchor(p), Eigen::Vector2d(40, 30));
  EXPECT_TRUE(universal_translation(p).isApprox(Eigen::Vector3d(-29, 42, 3), 1e-12));

  p.rotation_deg = {180, 0, 0};  // upside down: world Y = -panel y, the bottom midpoint
  p.translation = {0, 0, 0};
  EXPECT_EQ(universal_anchor(p), Eigen::Vector2d(20, 0));
  EXPECT_TRUE(universal_translation(p).isApprox(Eigen::Vector3d(20, 0, 0), 1e-12));
}

TEST(Placement, OriginTranslationInvertsUniversal) {
  Panel p;
  p.vertices = {{-12, 3}, {25, -8}, {30, 41}, {-5, 33}};
  p.rotation_deg = {17, -63, 141};
  p.translation = {3.5, -120.25, 44};
  const Eigen::Vector3d t_universal = universal_translation(p);
  EXPECT_FALSE(t_universal.isApprox(p.translation, 1e-3));
  Panel shape = p;
  shape.translation = {999, 999, 999};  // ignored by the inverse
  EXPECT_TRUE(origin_translation_from_universal(shape, t_universal).isApprox(p.translation, 1e-12));
}

}  // namespace
}  // namespace nt
