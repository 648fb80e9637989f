// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/registry.hpp"
#include "stages/io/output_file.hpp"
#include "scan/ply_file.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace nt {
namespace fs = std::filesystem;

class WriteCloud : public Stage {
  std::string file_;
  bool binary_ = true;

  void declare(Params& p) override {
    p.add("file", &file_, "points.ply", "File name in the input's output folder");
    p.add("binary", &binary_, true, "Binary PLY (false: ASCII)");
  }
  void prepare() override {
    if (file_.empty() || fs::path(file_).has_parent_path() || fs::path(file_).extension() != ".ply")
      throw StageError("option 'file' must be a plain file name ending in .ply, got \"" + file_ + "\"");
  }
  Needs needs() const override { return Data::Cloud; }

  void run(Packet& packet) const override { write_ply_atomic(*packet.cloud, output_file(packet, file_), binary_); }
};

NT_REGISTER_STAGE(WriteCloud, "io.write_cloud", "Write the point cloud as PLY");

}  // namespace nt
