// SPDX-License-Identifier: BSD-3-Clause
#include "garment/mesh_io.hpp"
#include "garment/specification.hpp"
#include "garment/svg.hpp"
#include "pipeline/registry.hpp"
#include "stages/io/output_file.hpp"
#include "stages/synth/body_option.hpp"
#include "stages/synth/scan_imitation_option.hpp"

namespace nt {

class WriteSample : public Stage {
  bool scan_ = true, svg_ = true;
  ScanImitationOption imitation_;
  BodyOption body_;

  void declare(Params& p) override {
    p.add("scan_imitation", &scan_, true, "Also write <name>_scan_imitation.obj, the faces a scanner would see");
    imitation_.declare(p);
    p.add("svg", &svg_, true, "Also write <name>_pattern.svg");
    body_.declare(p);
  }
  void prepare() override {
    imitation_.check();
    if (scan_) body_.model();
  }
  Needs needs() const override { return Data::Truth | Data::Mesh; }

  static std::vector<std::string> labels_of(const Mesh& mesh) {
    std::vector<std::string> out;
    for (int l : mesh.labels) out.push_back(mesh.label_names.at(size_t(l)));
    return out;
  }

  // Writes the dataset's files for one sample, named after its folder.
  void run(Packet& packet) const override {
    const std::string name = std::filesystem::path(packet.id).filename().string();
    write_specification(*packet.truth, output_file(packet, "specification.json"));
    write_obj(*packet.mesh, output_file(packet, name + "_sim.obj"));
    write_segmentation_labels(labels_of(*packet.mesh), output_file(packet, name + "_sim_segmentation.txt"));
    if (scan_) {
      synth::ScanImitationOptions o = imitation_.options;
      o.seed = packet.seed_for(0x5ca9);
      const Mesh scanned = synth::imitate_scan(*packet.mesh, body_.model().mesh, o);
      write_obj(scanned, output_file(packet, name + "_scan_imitation.obj"));
      write_segmentation_labels(labels_of(scanned), output_file(packet, name + "_scan_imitation_segmentation.txt"));
    }
    if (svg_) write_svg(*packet.truth, output_file(packet, name + "_pattern.svg"));
  }
};

NT_REGISTER_STAGE(WriteSample, "synth.write_sample", "Write a synthetic sample in the dataset's layout");

}  // namespace nt
