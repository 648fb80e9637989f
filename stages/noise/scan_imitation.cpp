#include "pipeline/registry.hpp"
#include "stages/synth/body_option.hpp"
#include "synth/scan_imitation.hpp"

namespace nt {

class ScanImitation : public Stage {
  int rays_ = 30, min_visible_ = 4, seed_ = 0;
  bool occlude_body_ = true;
  BodyOption body_;

  void declare(Params& p) override {
    p.add("rays", &rays_, 30, "Rays cast from each face centre in random directions").min(1);
    p.add("min_visible", &min_visible_, 4, "A face stays when at least this many of its rays reach the camera box").min(1);
    p.add("seed", &seed_, 0, "Random seed (combined with the input's id)");
    p.add("occlude_body", &occlude_body_, true, "The body hides what is behind it (false: only the garment occludes)");
    body_.declare(p);
  }
  void prepare() override {
    if (min_visible_ > rays_) throw StageError("min_visible (" + std::to_string(min_visible_) + ") exceeds rays (" +
                                               std::to_string(rays_) + ")");
    if (occlude_body_) body_.model();  // load once, before packets run
  }
  Needs needs() const override { return Data::Mesh; }
  Data provides() const override { return Data::Mesh; }

  void run(Packet& packet) const override {
    synth::ScanImitationOptions o;
    o.rays = rays_;
    o.min_visible = min_visible_;
    o.seed = packet.seed_for(std::uint64_t(seed_));
    const TriangleMesh none;
    Mesh scanned = synth::imitate_scan(*packet.mesh, occlude_body_ ? body_.model().mesh : none, o);
    if (scanned.faces.rows() == 0) throw StageError("scan imitation removed every face");
    packet.metadata["scan_imitation_kept_faces"] =
        std::to_string(scanned.faces.rows()) + "/" + std::to_string(packet.mesh->faces.rows());
    packet.mesh = std::move(scanned);
  }
};

NT_REGISTER_STAGE(ScanImitation, "noise.scan_imitation", "Remove the mesh faces a 3D scanner around the body would not see");

}  // namespace nt
