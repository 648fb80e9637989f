#pragma once
// Writing a PCL cloud as PLY without leaving a half-written file: a temporary
// beside the target, renamed into place when complete.

#include "pipeline/stage.hpp"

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
  if (pcl::PLYWriter().write(temp.string(), cloud, binary, false) < 0) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw StageError("cannot write " + target.string());
  }
  std::filesystem::rename(temp, target);
}

}  // namespace nt
