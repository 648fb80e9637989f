// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/registry.hpp"
#include "stages/synth/body_option.hpp"
#include "stages/synth/scan_imitation_option.hpp"

namespace nt {

class ScanImitation : public Stage {
  ScanImitationOption scan_;
  int seed_ = 0;
  bool occlude_body_ = true;
  BodyOption body_;

  void declare(Params& p) override {
    scan_.declare(p);
    p.add("seed", &seed_, 0, "Random seed (combined with the input's id)");
    p.add("occlude_body", &occlude_body_, true, "The body hides what is behind it (false: only the garment occludes)");
    body_.declare(p);
  }
  void prepare() override {
    scan_.check();
    if (occlude_body_) body_.model();  // load once, before packets run
  }
  Needs needs() const override { return Data::Mesh; }
  Data provides() const override { return Data::Mesh; }

  void run(Packet& packet) const override {
    synth::ScanImitationOptions o = scan_.options;
    o.seed = packet.seed_for(std::uint64_t(seed_));
    const TriangleMesh none;
    Mesh scanned = synth::imitate_scan(*packet.mesh, occlude_body_ ? body_.model().mesh : none, o);
    if (scanned.faces.rows() == 0) throw StageError("scan imitation removed every face");
    packet.metadata["scan_imitation_kept_faces"] =
        std::to_string(scanned.faces.rows()) + "/" + std::to_string(packet.mesh->faces.rows());
    packet.mesh = std::move(scanned);
  }
};

NT_REGISTER_STAGE(ScanImitation, "noise.scan_imitation",
                  "Remove the mesh faces a 3D scanner around the body would not see");

}  // namespace nt
