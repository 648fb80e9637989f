// pcl.align: scan frame -> training frame. Units from an option or guessed from
// the garment's size; up and facing direction from options, or estimated; the
// centroid moved where the training garments sit. The transform is recorded in
// the packet so that outputs can be written back in the scan's frame.
#include "stages/pcl/align.hpp"

#include "garment/mesh_sampling.hpp"
#include "pipeline/registry.hpp"
#include "stages/io/scan_io.hpp"

#include <pcl/common/centroid.h>
#include <pcl/common/transforms.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace nt {
namespace {

const std::vector<std::string> kAxisChoices{"+x", "-x", "+y", "-y", "+z", "-z", "auto"};

double unit_scale(const std::string& units, double diagonal, std::vector<std::string>& notes) {
  if (units == "keep" || units == "cm") return 1;
  if (units == "mm") return 0.1;
  if (units == "m") return 100;
  if (units == "in") return 2.54;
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
    const Eigen::Vector3d facing = Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitY()).inverse() *
                                   Eigen::Vector3d::UnitZ();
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

std::optional<Eigen::Affine3d> recorded_alignment(const Packet& packet) {
  const auto it = packet.metadata.find("align.to_training");
  if (it == packet.metadata.end()) return std::nullopt;
  std::istringstream in(it->second);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) in >> m(r, c);
  if (!in) throw std::runtime_error(packet.source.string() + ": unreadable align.to_training \"" + it->second + "\"");
  return Eigen::Affine3d(m);
}

void record_alignment(Packet& packet, const Eigen::Affine3d& to_training) {
  const Eigen::Affine3d total = recorded_alignment(packet).value_or(Eigen::Affine3d::Identity());
  const Eigen::Matrix4d m = (to_training * total).matrix();
  std::ostringstream out;
  out.precision(17);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out << (r || c ? " " : "") << m(r, c);
  packet.metadata["align.to_training"] = out.str();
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

class Align : public Stage {
  AlignOptions o_;
  std::vector<double> target_{0, 0, 0};

  void declare(Params& p) override {
    p.add_choice("units", &o_.units, "auto", {"auto", "keep", "cm", "mm", "m", "in"},
                 "Length unit of the input; auto guesses metres or millimetres from the size (with a warning)");
    p.add_choice("up", &o_.up, "+y", kAxisChoices,
                 "The input's up axis; auto: the longer of the two axes across the front (with a warning)");
    p.add_choice("front", &o_.front, "+z", kAxisChoices,
                 "The direction the garment faces; auto: the principal axis of least spread, signed +z for a Y-up input and -y for a Z-up one (with a warning)");
    p.add_choice("center", &o_.center, "xyz", {"xyz", "xz", "none"},
                 "Move the centroid (by area for a mesh) to `target` along these axes; the models are trained "
                 "with xyz and target (0, 0, 0)");
    p.add("target", &target_, {0, 0, 0}, "Where the centroid goes, cm, in the networks' frame (x, y, z)");
  }
  void prepare() override {
    if (target_.size() != 3) throw StageError("target needs 3 numbers (x, y, z), got " + std::to_string(target_.size()));
    o_.target = Eigen::Vector3d(target_[0], target_[1], target_[2]);
    if (o_.up != "auto" && o_.front != "auto" && std::abs(axis_direction(o_.up).dot(axis_direction(o_.front))) > 0.5)
      throw StageError("up (" + o_.up + ") and front (" + o_.front + ") are the same axis");
  }
  Needs needs() const override { return Data::Geometry; }
  Data provides() const override { return Data::None; }

  void run(Packet& packet) override {
    const Eigen::MatrixX3f pts = packet.mesh ? packet.mesh->vertices : cloud_points(*packet.cloud);
    Alignment a;
    try {
      std::optional<Eigen::Vector3d> centroid;
      if (packet.mesh && packet.mesh->faces.rows() > 0) centroid = area_centroid(*packet.mesh);
      a = estimate_alignment(pts.cast<double>(), o_, centroid);
    } catch (const std::exception& e) {
      throw StageError(packet.source.string() + ": " + e.what());
    }
    const Eigen::Affine3f t = a.to_training.cast<float>();
    if (packet.mesh) packet.mesh->vertices = (packet.mesh->vertices * t.linear().transpose()).rowwise() + t.translation().transpose();
    if (packet.cloud) {
      auto moved = std::make_shared<Cloud>();
      pcl::transformPointCloud(*packet.cloud, *moved, t);
      packet.cloud = moved;
    }
    record_alignment(packet, a.to_training);
    for (auto& note : a.notes) packet.warnings.push_back(note);
  }
};

NT_REGISTER_STAGE(Align, "pcl.align",
                  "Bring a scan into the training frame: units, up and front axes, centring; the transform is recorded");

}  // namespace nt
