// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Bringing a scan into the networks' frame (cm, Y up, facing +Z, the surface's
// centroid at the origin) and back: the math of pcl.align, on plain points.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace nt {

struct AlignOptions {
  std::string units = "auto";       // auto, keep, cm, mm, m, in
  std::string up = "+y";            // +x -x +y -y +z -z, or auto
  std::string front = "+z";         // the same, or auto
  std::string center = "xyz";       // xyz, xz, none
  Eigen::Vector3d target{0, 0, 0};  // where the centroid goes (the axes `center` names)
};

struct Alignment {
  Eigen::Affine3d to_training = Eigen::Affine3d::Identity();  // scan frame -> training frame
  double scale = 1;                                           // the unit conversion inside to_training
  std::vector<std::string> notes;                             // guesses made, for the packet's warnings
};

// Thrown for options that cannot make a frame (e.g. up and front parallel).
// `points` are in the scan's own frame and units; `centroid` (same frame) is the
// surface's area centroid where the input is a mesh, else the points' mean is taken.
Alignment estimate_alignment(const Eigen::MatrixX3d& points, const AlignOptions& options,
                             const std::optional<Eigen::Vector3d>& centroid = std::nullopt);

// "+y" -> (0, 1, 0); throws std::invalid_argument for anything else.
Eigen::Vector3d axis_direction(const std::string& name);

// Centimetres in one "cm", "mm", "m" or "in"; throws std::invalid_argument for anything else.
double cm_per_unit(const std::string& unit);

// The rigid motion that takes the networks' frame back to the input's, in cm (the
// unit conversion left out: patterns stay in cm): rotation R^T, translation -R^T t
// for to_training = t + s * R.
Eigen::Isometry3d input_motion_cm(const Eigen::Affine3d& to_training);

}  // namespace nt
