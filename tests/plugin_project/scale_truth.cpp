// SPDX-License-Identifier: BSD-3-Clause
// Scales the ground-truth pattern's panels (an outside author's stage).
#include <pipeline/registry.hpp>

class ScaleTruth : public nt::Stage {
  double factor_ = 1.0;
  void declare(nt::Params& p) override { p.add("factor", &factor_, 1.0, "Scale factor").min(0.01); }
  nt::Needs needs() const override { return nt::Data::Truth; }
  void run(nt::Packet& packet) const override {
    for (auto& panel : packet.truth->panels)
      for (auto& v : panel.vertices) v *= factor_;
  }
};
NT_REGISTER_STAGE(ScaleTruth, "my.scale_truth", "Scale the ground-truth panels")
