// SPDX-License-Identifier: BSD-3-Clause
#include "garment/alignment.hpp"
#include "garment/mesh_io.hpp"
#include "garment/panel_classes.hpp"
#include "garment/specification.hpp"
#include "pipeline/registry.hpp"
#include "scan/scan_io.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <map>

namespace nt {
namespace fs = std::filesystem;

class LoadScan : public Stage {
  std::string units_, expect_;
  bool truth_ = true, labels_ = true;
  fs::path classes_file_;
  PanelClasses classes_ = PanelClasses::defaults();

  void declare(Params& p) override {
    p.add_choice("units", &units_, "cm", {"cm", "mm", "m", "in"},
                 "Length unit of the file's coordinates; converted to cm");
    p.add_choice("expect", &expect_, "auto", {"auto", "mesh", "cloud"},
                 "What the file must hold: auto takes a mesh when it has faces, else a point cloud");
    p.add("truth", &truth_, true, "Read specification.json beside the scan as the ground-truth pattern when present");
    p.add("labels", &labels_, true,
          "Read <name>_segmentation.txt beside a mesh as per-vertex panel labels when present");
    p.add("panel_classes", &classes_file_, fs::path(),
          "Panel class list (JSON) for naming truth panels; default: the 23 classes")
        .must_exist();
  }
  void prepare() override {
    if (!classes_file_.empty()) classes_ = PanelClasses::load(classes_file_);
  }
  Data provides() const override {
    const Data geometry = expect_ == "mesh" ? Data::Mesh : expect_ == "cloud" ? Data::Cloud : Data::Geometry;
    return geometry | Data::Truth;
  }

  void run(Packet& packet) const override {
    Scan scan = read_scan(packet.source, cm_per_unit(units_));
    if (expect_ == "mesh" && !scan.mesh)
      throw StageError("mesh has no faces (" + std::to_string(scan.cloud->size()) +
                       " vertices only); expect: mesh needs a triangle mesh");
    if (expect_ == "cloud" && scan.mesh) {
      scan.cloud = make_cloud(scan.mesh->vertices);
      scan.mesh.reset();
    }
    packet.mesh = std::move(scan.mesh);
    packet.cloud = std::move(scan.cloud);
    packet.metadata["units"] = units_;
    if (packet.mesh && labels_) attach_labels(packet);
    const fs::path spec = packet.source.parent_path() / "specification.json";
    if (truth_ && fs::exists(spec)) {
      packet.truth = read_specification(spec);
      assign_panel_classes(*packet.truth, classes_);
    }
  }

  void attach_labels(Packet& packet) const {
    const std::string stem = packet.source.stem().string();
    const fs::path file = packet.source.parent_path() / (stem + "_segmentation.txt");
    if (!fs::exists(file)) return;
    const std::vector<std::string> labels = read_segmentation_labels(file);
    Mesh& mesh = *packet.mesh;
    if (Eigen::Index(labels.size()) != mesh.vertices.rows()) {
      packet.warnings.push_back({name(), file.string() + ": " + std::to_string(labels.size()) + " labels for " +
                                             std::to_string(mesh.vertices.rows()) + " vertices; labels ignored"});
      return;
    }
    std::map<std::string, int> index;
    for (const auto& l : labels) {
      auto [it, fresh] = index.emplace(l, int(mesh.label_names.size()));
      if (fresh) mesh.label_names.push_back(l);
      mesh.labels.push_back(it->second);
    }
  }
};

NT_REGISTER_STAGE(LoadScan, "io.load_scan", "Read a mesh or point cloud (PLY, OBJ, PCD, XYZ/TXT) and its ground truth");

}  // namespace nt
