// SPDX-License-Identifier: BSD-3-Clause
// Bringing a scan into the networks' frame: units from an option or guessed
// from the garment's size; up and facing direction from options, or estimated;
// the centroid moved where the training garments sit.
#include "garment/alignment.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace nt {
namespace {

double unit_scale(const std::string& units, double diagonal, std::vector<std::string>& notes) {
  if (units == "keep") return 1;
  if (units != "auto") return cm_per_unit(units);
  // A garment's bounding box diagonal is 40 to 300 cm; metres and millimetres
  // put it two decades below or above that.
  std::ostringstream why;
  if (diagonal < 8) {
    why << "units guessed as metres from the size (bounding box diagonal " << diagonal << "); set units if wrong";
    notes.push_back(why.str());
    return 100;
  }
  if (diagonal > 800) {
    why << "units guessed as millimetres from the size (bounding box diagonal " << diagonal << "); set units if wrong";
    notes.push_back(why.str());
    return 0.1;
  }
  return 1;
}

}  // namespace

double cm_per_unit(const std::string& unit) {
  static const std::map<std::string, double> table{{"cm", 1.0}, {"mm", 0.1}, {"m", 100.0}, {"in", 2.54}};
  const auto it = table.find(unit);
  if (it == table.end()) throw std::invalid_argument("\"" + unit + "\" is not a length unit (cm, mm, m or in)");
  return it->second;
}

Eigen::Vector3d axis_direction(const std::string& name) {
  if (name.size() == 2 && (name[0] == '+' || name[0] == '-') && name[1] >= 'x' && name[1] <= 'z') {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    a[name[1] - 'x'] = name[0] == '+' ? 1 : -1;
    return a;
  }
  throw std::invalid_argument("\"" + name + "\" is not an axis (+x, -x, +y, -y, +z or -z)");
}

Alignment estimate_alignment(const Eigen::MatrixX3d& points, const AlignOptions& o,
                             const std::optional<Eigen::Vector3d>& surface_centroid) {
  if (points.rows() < 3) throw std::invalid_argument("needs at least 3 points, got " + std::to_string(points.rows()));
  Alignment a;
  const Eigen::Vector3d lo = points.colwise().minCoeff(), hi = points.colwise().maxCoeff();
  a.scale = unit_scale(o.units, (hi - lo).norm(), a.notes);
  if (a.scale * (hi - lo).norm() < 1) {  // a garment spans tens of cm
    char span[64];
    std::snprintf(span, sizeof span, "%g", a.scale * (hi - lo).norm());
    throw std::invalid_argument(std::string("the points span ") + span +
                                " cm (bounding box diagonal): they lie at one place, which is no garment");
  }

  // Front: a garment is flattest front to back, so "auto" takes the principal
  // axis of least spread. Up: "auto" takes, of the two coordinate axes across the
  // front, the one along which the garment is longer, pointing to +.
  Eigen::Vector3d front = Eigen::Vector3d::Zero(), up;
  if (o.front == "auto") {
    const Eigen::RowVector3d mean = points.colwise().mean();
    const Eigen::MatrixX3d centred = points.rowwise() - mean;
    const Eigen::Matrix3d covariance = centred.transpose() * centred / double(points.rows());
    front = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);  // ascending
  } else {
    front = axis_direction(o.front);
  }
  if (o.up == "auto") {
    Eigen::Index skip;
    front.cwiseAbs().maxCoeff(&skip);
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < 3; ++i)
      if (i != skip && (best < 0 || hi[i] - lo[i] > hi[best] - lo[best])) best = i;
    up = Eigen::Vector3d::Unit(best);
    a.notes.push_back(std::string("up axis guessed as +") + char('x' + best) +
                      " (the longer axis across the front); set up if wrong");
  } else {
    up = axis_direction(o.up);
  }
  if (o.front == "auto") {
    // The sign: towards where the shortest turn that brings up to +y takes +z
    // from (+z for Y-up scans, -y for Z-up ones).
    const Eigen::Vector3d facing =
        Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitY()).inverse() * Eigen::Vector3d::UnitZ();
    if (front.dot(facing) < 0) front = -front;
    a.notes.push_back("facing direction estimated from the shape as (" + std::to_string(front.x()) + ", " +
                      std::to_string(front.y()) + ", " + std::to_string(front.z()) + "); set front if wrong");
  }
  // Up is kept; front is made perpendicular to it.
  const Eigen::Vector3d across = front - front.dot(up) * up;
  if (across.norm() < 0.3)
    throw std::invalid_argument("up and front directions are (nearly) parallel: no frame can be made of them");
  front = across.normalized();
  const Eigen::Vector3d left = up.cross(front);  // training frame: x = y cross z
  Eigen::Matrix3d rotation;
  rotation.row(0) = left.transpose();
  rotation.row(1) = up.transpose();
  rotation.row(2) = front.transpose();

  const Eigen::Affine3d turned = Eigen::Affine3d(Eigen::Scaling(a.scale) * rotation);
  const Eigen::Vector3d centroid =
      turned * surface_centroid.value_or(Eigen::Vector3d(points.colwise().mean().transpose()));
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  if (o.center == "xz" || o.center == "xyz") {
    shift.x() = o.target.x() - centroid.x();
    shift.z() = o.target.z() - centroid.z();
    if (o.center == "xyz") shift.y() = o.target.y() - centroid.y();
  }
  a.to_training = Eigen::Translation3d(shift) * turned;
  return a;
}

Eigen::Isometry3d input_motion_cm(const Eigen::Affine3d& to_training) {
  const Eigen::Matrix3d linear = to_training.linear();
  const double scale = std::cbrt(std::abs(linear.determinant()));
  const Eigen::Matrix3d rotation = linear / scale;
  Eigen::Isometry3d back = Eigen::Isometry3d::Identity();
  back.linear() = rotation.transpose();
  back.translation() = -(rotation.transpose() * to_training.translation());
  return back;
}

}  // namespace nt
