// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where a panel sits in 3D, and the encodings of that placement the networks use.
// A panel point (x, y) is at R * [x, y, 0] + T in the world (cm, Y up), with
// R = Rz * Ry * Rx from the panel's Euler XYZ angles in degrees.
//
//   Eigen::Vector4d q = nt::quaternion_xyzw(nt::quaternion_from_euler_deg(panel.rotation_deg));
//   Eigen::Vector3d t = nt::universal_translation(panel);
//   // ... and back, from a predicted shape + rotation:
//   panel.translation = nt::origin_translation_from_universal(panel, t);

#include "garment/pattern.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <utility>

namespace nt {

// R = Rz(z) * Ry(y) * Rx(x), angles in degrees.
Eigen::Matrix3d rotation_from_euler_deg(const Eigen::Vector3d& xyz_deg);
// Angles in (-180, 180], the y angle in [-90, 90]. At gimbal lock (y = +-90) the
// split between x and z is not unique: z is set to 0 and x carries the rest.
Eigen::Vector3d euler_deg_from_rotation(const Eigen::Matrix3d& rotation);

// Unit quaternions with w >= 0: q and -q are the same rotation, and a fixed sign
// gives the networks one target per rotation.
Eigen::Quaterniond quaternion_from_rotation(const Eigen::Matrix3d& rotation);
Eigen::Quaterniond quaternion_from_euler_deg(const Eigen::Vector3d& xyz_deg);
Eigen::Vector3d euler_deg_from_quaternion(const Eigen::Quaterniond& q);
// As the 4-vector (x, y, z, w), scalar last, and back. The inverse normalizes
// (network outputs are not unit length); a zero vector throws std::invalid_argument.
Eigen::Vector4d quaternion_xyzw(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternion_from_xyzw(const Eigen::Vector4d& xyzw);

Eigen::Matrix3d panel_rotation(const Panel& panel);
// World position (cm) of a panel-space point.
Eigen::Vector3d to_world(const Panel& panel, const Eigen::Vector2d& point);

// The corners (low, high) of the panel's vertices' 2D bounding box. Throws
// std::invalid_argument for a panel without vertices.
std::pair<Eigen::Vector2d, Eigen::Vector2d> panel_box(const Panel& panel);

// The panel-space point the universal translation is measured at: of the four
// side midpoints of the vertices' 2D bounding box (bottom, right, top, left),
// the one highest in world Y under the panel's rotation (the first of equals, to
// 1e-9 cm). Depends only on the vertices and the rotation, not the translation.
Eigen::Vector2d universal_anchor(const Panel& shape_and_rotation);
// World position of that anchor: R * [m2d, 0] + T.
Eigen::Vector3d universal_translation(const Panel& panel);
// Every panel moved rigidly: p -> rotation * p + translation (rotation orthonormal).
void move_pattern(Pattern& pattern, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

// The inverse: T_origin = T_univ - R * [m2d, 0] (the panel's own translation is ignored).
Eigen::Vector3d origin_translation_from_universal(const Panel& shape_and_rotation, const Eigen::Vector3d& t_universal);

}  // namespace nt
