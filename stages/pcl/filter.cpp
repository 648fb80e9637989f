// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/registry.hpp"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace nt {

class Filter : public Stage {
  bool outliers_ = true;
  int neighbours_ = 8;
  double std_ratio_ = 2.0, voxel_cm_ = 0.0;

  void declare(Params& p) override {
    p.add("outliers", &outliers_, true, "Remove statistical outliers (points far from their neighbours)");
    p.add("neighbours", &neighbours_, 8, "Neighbours used for a point's mean distance").min(1);
    p.add("std_ratio", &std_ratio_, 2.0, "A point is an outlier beyond mean + std_ratio * stddev of the mean distances")
        .min(0);
    p.add("voxel_cm", &voxel_cm_, 0.0, "Voxel grid leaf size in cm; 0 keeps every point").min(0);
  }
  Needs needs() const override { return Data::Cloud; }
  Data provides() const override { return Data::Cloud; }

  void run(Packet& packet) const override {
    auto cloud = std::make_shared<Cloud>(*packet.cloud);
    if (outliers_) {
      pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
      sor.setInputCloud(cloud);
      sor.setMeanK(neighbours_);
      sor.setStddevMulThresh(std_ratio_);
      auto out = std::make_shared<Cloud>();
      sor.filter(*out);
      cloud = out;
    }
    if (voxel_cm_ > 0) {
      pcl::VoxelGrid<pcl::PointXYZ> grid;
      grid.setInputCloud(cloud);
      grid.setLeafSize(float(voxel_cm_), float(voxel_cm_), float(voxel_cm_));
      auto out = std::make_shared<Cloud>();
      grid.filter(*out);
      cloud = out;
    }
    if (cloud->empty()) throw StageError("filtering removed every point");
    packet.cloud = cloud;
    packet.cloud_labels.clear();  // the filters do not say which points survived
  }
};

NT_REGISTER_STAGE(Filter, "pcl.filter", "Statistical outlier removal and voxel-grid downsampling of the cloud");

}  // namespace nt
