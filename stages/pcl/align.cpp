// SPDX-License-Identifier: BSD-3-Clause
// pcl.align: scan frame -> training frame (garment/alignment.hpp). The motion
// is kept in the packet (Data::Alignment) so that outputs can be written back
// in the scan's frame.
#include "garment/alignment.hpp"
#include "garment/mesh_sampling.hpp"
#include "pipeline/registry.hpp"
#include "scan/scan_io.hpp"

#include <pcl/common/transforms.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>

namespace nt {
namespace {

const std::vector<std::string> kAxisChoices{"+x", "-x", "+y", "-y", "+z", "-z", "auto"};

}  // namespace

class Align : public Stage {
  AlignOptions o_;
  std::vector<double> target_{0, 0, 0};

  void declare(Params& p) override {
    p.add_choice("units", &o_.units, "auto", {"auto", "keep", "cm", "mm", "m", "in"},
                 "Length unit of the input; auto guesses metres or millimetres from the size (with a warning)");
    p.add_choice("up", &o_.up, "+y", kAxisChoices,
                 "The input's up axis; auto: the longer of the two axes across the front (with a warning)");
    p.add_choice("front", &o_.front, "+z", kAxisChoices,
                 "The direction the garment faces; auto: the principal axis of least spread, signed +z for a Y-up "
                 "input and -y for a Z-up one (with a warning)");
    p.add_choice("center", &o_.center, "xyz", {"xyz", "xz", "none"},
                 "Move the centroid (by area for a mesh) to `target` along these axes; the models are trained "
                 "with xyz and target (0, 0, 0)");
    p.add("target", &target_, {0, 0, 0}, "Where the centroid goes, cm, in the networks' frame (x, y, z)");
  }
  void prepare() override {
    if (target_.size() != 3)
      throw StageError("target needs 3 numbers (x, y, z), got " + std::to_string(target_.size()));
    o_.target = Eigen::Vector3d(target_[0], target_[1], target_[2]);
    if (o_.up != "auto" && o_.front != "auto" && std::abs(axis_direction(o_.up).dot(axis_direction(o_.front))) > 0.5)
      throw StageError("up (" + o_.up + ") and front (" + o_.front + ") are the same axis");
  }
  Needs needs() const override { return Data::Geometry; }
  Data provides() const override { return Data::Alignment; }

  void run(Packet& packet) const override {
    const Eigen::MatrixX3f pts = packet.mesh ? packet.mesh->vertices : cloud_points(*packet.cloud);
    std::optional<Eigen::Vector3d> centroid;
    if (packet.mesh && packet.mesh->faces.rows() > 0) centroid = area_centroid(*packet.mesh);
    const Alignment a = estimate_alignment(pts.cast<double>(), o_, centroid);
    const Eigen::Affine3f t = a.to_training.cast<float>();
    if (packet.mesh)
      packet.mesh->vertices = (packet.mesh->vertices * t.linear().transpose()).rowwise() + t.translation().transpose();
    if (packet.cloud) {
      auto moved = std::make_shared<Cloud>();
      pcl::transformPointCloud(*packet.cloud, *moved, t);
      packet.cloud = moved;
    }
    packet.to_training = a.to_training.matrix() * packet.to_training.value_or(Eigen::Matrix4d::Identity());
    for (auto& note : a.notes) packet.warnings.push_back({name(), note});
  }
};

NT_REGISTER_STAGE(
    Align, "pcl.align",
    "Bring a scan into the training frame: units, up and front axes, centring; the transform is recorded");

}  // namespace nt
