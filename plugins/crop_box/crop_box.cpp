// SPDX-License-Identifier: BSD-3-Clause
// An example stage plugin, written as an outside author would: one Stage
// subclass, one NT_REGISTER_STAGE line, built with neuraltailor_add_stage_plugin.

#include <pipeline/registry.hpp>

#include <pcl/filters/crop_box.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

class CropBox : public nt::Stage {
  std::vector<double> min_cm_, max_cm_;
  bool outside_ = false;

  void declare(nt::Params& p) override {
    p.add("min", &min_cm_, {-1e4, -1e4, -1e4}, "Lower corner of the box [x, y, z], cm").length(3);
    p.add("max", &max_cm_, {1e4, 1e4, 1e4}, "Upper corner of the box [x, y, z], cm").length(3);
    p.add("outside", &outside_, false, "Keep the points outside the box instead of those inside");
  }
  void prepare() override {
    for (int i = 0; i < 3; ++i)
      if (min_cm_[size_t(i)] >= max_cm_[size_t(i)])
        throw nt::StageError("min must be below max on every axis (axis " + std::to_string(i) + ": " +
                             std::to_string(min_cm_[size_t(i)]) + " >= " + std::to_string(max_cm_[size_t(i)]) + ")");
  }
  nt::Needs needs() const override { return nt::Data::Cloud; }
  nt::Data provides() const override { return nt::Data::Cloud; }

  void run(nt::Packet& packet) const override {
    pcl::CropBox<pcl::PointXYZ> box;
    box.setInputCloud(packet.cloud);
    box.setMin(Eigen::Vector4f(float(min_cm_[0]), float(min_cm_[1]), float(min_cm_[2]), 1.f));
    box.setMax(Eigen::Vector4f(float(max_cm_[0]), float(max_cm_[1]), float(max_cm_[2]), 1.f));
    box.setNegative(outside_);
    auto out = std::make_shared<nt::Cloud>();
    box.filter(*out);
    if (out->empty()) throw nt::StageError("the crop box keeps no point");
    packet.cloud = out;
    packet.cloud_labels.clear();
  }
};

NT_REGISTER_STAGE(CropBox, "pcl.crop_box", "Keep the points inside (or outside) an axis-aligned box")
