// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Writing a PCL cloud as PLY without leaving a half-written file: PCL writes a
// temporary beside the target; its header is read back and the file's size
// checked against what that header needs (PCL does not report a write that
// failed half-way, on a full disk or past a file size limit); then it is
// flushed and renamed into place.

#include "garment/atomic_file.hpp"
#include <stdexcept>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>

#include <unistd.h>

#include <filesystem>
#include <string>

namespace nt {

template <class Point>
void write_ply_atomic(const pcl::PointCloud<Point>& cloud, const std::filesystem::path& target, bool binary) {
  const std::filesystem::path temp =
      target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  auto give_up = [&](const std::string& why) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw std::runtime_error("cannot write " + target.string() + ": " + why);
  };
  if (pcl::PLYWriter().write(temp.string(), cloud, binary, false) < 0) give_up("PCL's PLY writer failed");
  pcl::PCLPointCloud2 back;
  if (pcl::io::loadPLYFile(temp.string(), back) < 0 || std::size_t(back.width) * back.height != cloud.size() ||
      back.data.size() < std::size_t(back.width) * back.height * back.point_step)
    give_up("the file came out incomplete (a full disk, or a file size limit?)");
  commit_file_atomic(temp, target);
}

}  // namespace nt
