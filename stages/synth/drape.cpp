// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/registry.hpp"
#include "stages/synth/body_option.hpp"
#include "stages/synth/draped_mesh.hpp"
#include "synth/pattern_drape.hpp"

#include <cstdio>

namespace nt {

class Drape : public Stage {
  double edge_cm_ = 1.75;
  synth::DrapeSettings settings_;
  BodyOption body_;

  void declare(Params& p) override {
    p.add("edge_cm", &edge_cm_, 1.75, "Target triangle edge length of the panel meshes, cm").range(0.5, 10);
    p.add("substeps", &settings_.substeps, settings_.substeps, "Solver substeps per frame").min(1);
    p.add("max_frames", &settings_.max_frames, settings_.max_frames, "Frames (1/60 s) at most before giving up").min(1);
    p.add("thickness_cm", &settings_.thickness_cm, settings_.thickness_cm,
          "Collision thickness between cloth and body, cm")
        .min(0);
    p.add("friction", &settings_.friction, settings_.friction, "Friction coefficient against the body").range(0, 2);
    p.add("max_stitch_gap_cm", &settings_.max_stitch_gap_cm, settings_.max_stitch_gap_cm,
          "Quality gate: the largest gap between sewn vertices, cm")
        .min(0);
    p.add("max_penetrating_fraction", &settings_.max_penetrating_fraction, settings_.max_penetrating_fraction,
          "Quality gate: fraction of vertices allowed inside the body by more than 0.3 cm")
        .range(0, 1);
    body_.declare(p);
  }
  void prepare() override { body_.model(); }
  Needs needs() const override { return Data::Truth; }
  Data provides() const override { return Data::Mesh; }

  void run(Packet& packet) const override {
    synth::PanelMeshOptions mesh_options;
    mesh_options.edge_cm = edge_cm_;
    const synth::PatternDrape d = synth::drape_pattern(*packet.truth, body_.model().field, settings_, mesh_options);
    const synth::DrapeResult& result = d.result;
    char stats[200];
    std::snprintf(stats, sizeof stats,
                  "%d vertices, %d frames, %.2f s, stitch gap %.3f cm, inside %.2f %%, top down %.1f cm, median "
                  "vertex down %.1f cm",
                  int(d.garment.vertices.size()), result.frames, result.seconds, result.max_stitch_gap_cm,
                  100 * result.penetrating_fraction, result.top_sink_cm, result.median_sink_cm);
    packet.metadata["drape"] = stats;
    packet.metadata["drape_seconds"] = std::to_string(result.seconds);
    if (!result.passed) throw StageError("draping failed its quality gates: " + result.failure + " (" + stats + ")");
    packet.mesh = draped_mesh(d);
  }
};

NT_REGISTER_STAGE(Drape, "synth.drape",
                  "Mesh the pattern's panels and drape them on the body with the cloth simulator");

}  // namespace nt
