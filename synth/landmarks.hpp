// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Body measurements that garment components are placed by. World frame: cm,
// Y up, the body faces +Z, its left is +X. Measured from the body mesh
// (body.hpp); the defaults are a plausible adult in A-pose so that components
// can be built and tested without a body file.

#include <Eigen/Core>
#include <filesystem>

namespace nt::synth {

struct Landmarks {
  // Heights (Y) and points; "left" is +X.
  Eigen::Vector3d neck_base{0, 150, 0};       // centre of the neck at the shoulder line
  Eigen::Vector3d shoulder_left{19, 147, 0};  // outer end of the shoulder, left
  Eigen::Vector3d armpit_left{17, 130, 0};
  Eigen::Vector3d elbow_left{33, 112, -2};
  Eigen::Vector3d wrist_left{45, 90, 0};
  Eigen::Vector3d arm_direction_left{0.55, -0.83, 0};          // unit, shoulder to wrist
  double bust_height = 128, bust_width = 34, bust_depth = 24;  // full width / depth at the bust
  double waist_height = 108, waist_width = 28, waist_depth = 20;
  double hip_height = 92, hip_width = 36, hip_depth = 26;
  // Z of the middle of the torso section (front and back) at those heights.
  double bust_center_z = 0, waist_center_z = 0, hip_center_z = 0;
  double crotch_height = 80;
  double knee_height = 50;
  double ankle_height = 8;
  Eigen::Vector3d knee_left{10, 50, 0};
  Eigen::Vector3d ankle_left{11, 8, -2};
  double head_top = 172;
  double head_width = 16, head_depth = 20;

  // The right side mirrors the left across X = 0.
  static Eigen::Vector3d mirror(const Eigen::Vector3d& p) { return {-p.x(), p.y(), p.z()}; }
};

// Read / write as a small JSON file (all fields, cm).
Landmarks read_landmarks(const std::filesystem::path& file);
void write_landmarks(const Landmarks& landmarks, const std::filesystem::path& file);

}  // namespace nt::synth
