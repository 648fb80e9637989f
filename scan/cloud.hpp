// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The point cloud type every stage shares, declared without PCL's headers so
// that the packet stays cheap to include; code that works on clouds includes
// <pcl/point_cloud.h> and <pcl/point_types.h> itself.

namespace pcl {
struct PointXYZ;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace nt {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;  // cm

}  // namespace nt
