// SPDX-License-Identifier: BSD-3-Clause
#include "garment/mesh_io.hpp"
#include "pipeline/registry.hpp"
#include "stages/io/output_file.hpp"

namespace nt {

class WriteMesh : public Stage {
  std::string file_;
  bool labels_ = true;

  void declare(Params& p) override {
    p.add("file", &file_, "mesh.obj", "OBJ file name in the input's output folder");
    p.add("labels", &labels_, true,
          "Also write <name>_segmentation.txt (a panel label per vertex) when the mesh has labels");
  }
  void prepare() override {
    const std::filesystem::path f(file_);
    if (file_.empty() || f.has_parent_path() || f.extension() != ".obj")
      throw StageError("option 'file' must be a plain file name ending in .obj, got \"" + file_ + "\"");
  }
  Needs needs() const override { return Data::Mesh; }

  void run(Packet& packet) const override {
    write_obj(*packet.mesh, output_file(packet, file_));
    if (!labels_ || packet.mesh->labels.empty()) return;
    std::vector<std::string> names;
    for (int l : packet.mesh->labels) names.push_back(packet.mesh->label_names.at(size_t(l)));
    write_segmentation_labels(names,
                              output_file(packet, std::filesystem::path(file_).stem().string() + "_segmentation.txt"));
  }
};

NT_REGISTER_STAGE(WriteMesh, "io.write_mesh", "Write the mesh as OBJ, with its per-vertex panel labels");

}  // namespace nt
