// SPDX-License-Identifier: BSD-3-Clause
#include "garment/placement.hpp"

#include <cmath>
#include <stdexcept>

namespace nt {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// Keeps angles in (-180, 180] so that equal rotations print equal angles.
double wrap_degrees(double angle) {
  double wrapped = std::remainder(angle, 360.0);
  if (wrapped <= -180.0) wrapped += 360.0;
  return wrapped == 0.0 ? 0.0 : wrapped;  // no -0
}

}  // namespace

Eigen::Matrix3d rotation_from_euler_deg(const Eigen::Vector3d& xyz_deg) {
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(xyz_deg.x() * kDegree, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(xyz_deg.y() * kDegree, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(xyz_deg.z() * kDegree, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return rz * ry * rx;
}

Eigen::Vector3d euler_deg_from_rotation(const Eigen::Matrix3d& r) {
  // R = Rz Ry Rx has R(2,0) = -sin(y), R(2,1) = sin(x) cos(y), R(2,2) = cos(x) cos(y),
  // R(1,0) = sin(z) cos(y), R(0,0) = cos(z) cos(y).
  const double cos_y = std::hypot(r(0, 0), r(1, 0));
  const double y = std::atan2(-r(2, 0), cos_y);
  double x = 0, z = 0;
  if (cos_y > 1e-8) {  // below, rounding in x and z costs more than the lock approximation
    x = std::atan2(r(2, 1), r(2, 2));
    z = std::atan2(r(1, 0), r(0, 0));
  } else if (r(2, 0) < 0) {
    // y = +90: R(0,1) = sin(x - z), R(1,1) = cos(x - z).
    x = std::atan2(r(0, 1), r(1, 1));
  } else {
    // y = -90: R(0,1) = -sin(x + z), R(1,1) = cos(x + z).
    x = std::atan2(-r(0, 1), r(1, 1));
  }
  return {wrap_degrees(x / kDegree), wrap_degrees(y / kDegree), wrap_degrees(z / kDegree)};
}

Eigen::Quaterniond quaternion_from_rotation(const Eigen::Matrix3d& rotation) {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Quaterniond quaternion_from_euler_deg(const Eigen::Vector3d& xyz_deg) {
  return quaternion_from_rotation(rotation_from_euler_deg(xyz_deg));
}

Eigen::Vector3d euler_deg_from_quaternion(const Eigen::Quaterniond& q) {
  return euler_deg_from_rotation(q.normalized().toRotationMatrix());
}

Eigen::Vector4d quaternion_xyzw(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

Eigen::Quaterniond quaternion_from_xyzw(const Eigen::Vector4d& xyzw) {
  const double norm = xyzw.norm();
  if (!(norm > 0) || !std::isfinite(norm))
    throw std::invalid_argument("quaternion_from_xyzw: the quaternion has no direction (norm " + std::to_string(norm) +
                                ")");
  Eigen::Quaterniond q(xyzw.w() / norm, xyzw.x() / norm, xyzw.y() / norm, xyzw.z() / norm);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Matrix3d panel_rotation(const Panel& panel) { return rotation_from_euler_deg(panel.rotation_deg); }

Eigen::Vector3d to_world(const Panel& panel, const Eigen::Vector2d& point) {
  return panel_rotation(panel) * Eigen::Vector3d(point.x(), point.y(), 0) + panel.translation;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> panel_box(const Panel& panel) {
  if (panel.vertices.empty()) throw std::invalid_argument("panel '" + panel.name + "' has no vertices");
  Eigen::Vector2d low = panel.vertices.front(), high = low;
  for (const Eigen::Vector2d& v : panel.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  return {low, high};
}

Eigen::Vector2d universal_anchor(const Panel& panel) {
  if (panel.vertices.empty())
    throw std::invalid_argument("universal_anchor: panel '" + panel.name + "' has no vertices");
  const auto [low, high] = panel_box(panel);
  const Eigen::Vector2d centre = 0.5 * (low + high);
  const Eigen::Vector2d midpoints[4] = {
      {centre.x(), low.y()}, {high.x(), centre.y()}, {centre.x(), high.y()}, {low.x(), centre.y()}};
  const Eigen::Matrix3d r = panel_rotation(panel);
  // World Y of R * [m, 0]: the translation adds the same to all four.
  auto height = [&](const Eigen::Vector2d& m) { return r(1, 0) * m.x() + r(1, 1) * m.y(); };
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (height(midpoints[i]) > height(midpoints[best]) + 1e-9) best = i;
  return midpoints[best];
}

Eigen::Vector3d universal_translation(const Panel& panel) { return to_world(panel, universal_anchor(panel)); }

Eigen::Vector3d origin_translation_from_universal(const Panel& shape_and_rotation, const Eigen::Vector3d& t_universal) {
  const Eigen::Vector2d m = universal_anchor(shape_and_rotation);
  return t_universal - panel_rotation(shape_and_rotation) * Eigen::Vector3d(m.x(), m.y(), 0);
}

void move_pattern(Pattern& pattern, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  for (Panel& panel : pattern.panels) {
    panel.rotation_deg = euler_deg_from_rotation(rotation * panel_rotation(panel));
    panel.translation = rotation * panel.translation + translation;
  }
}

}  // namespace nt
