// SPDX-License-Identifier: BSD-3-Clause
// post.refit: the fit check. The predicted pattern is sewn and draped on the
// body by the project's simulator (synth/pattern_drape.hpp), as
// configs/drape_patterns.yaml would, and the draped garment is compared with
// the input (symmetric Chamfer distance, cm). The pattern is not changed.
#include "garment/errors.hpp"
#include "garment/mesh_sampling.hpp"
#include "garment/placement.hpp"
#include "pipeline/registry.hpp"
#include "garment/alignment.hpp"
#include "scan/sampling.hpp"
#include "scan/scan_io.hpp"
#include "stages/synth/body_option.hpp"
#include "stages/synth/draped_mesh.hpp"

#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>

namespace nt {

class Refit : public Stage {
  double edge_cm_ = 1.75;
  int samples_ = 5000;
  bool must_sew_ = false;
  synth::DrapeSettings settings_;
  BodyOption body_;

  void declare(Params& p) override {
    p.add("edge_cm", &edge_cm_, 1.75, "Target triangle edge length of the panel meshes, cm").range(0.5, 10);
    p.add("samples", &samples_, 5000, "Points sampled by area on each surface for the Chamfer distance")
        .range(100, 1000000);
    p.add("must_sew", &must_sew_, false, "Fail the input when its pattern cannot be sewn (else a warning)");
    p.add("substeps", &settings_.substeps, synth::kSewingCheckSubsteps,
          "Solver substeps per frame (predicted seams of unequal edges close better in smaller steps)")
        .min(1);
    body_.declare(p);
  }
  void prepare() override { body_.model(); }
  Needs needs() const override { return Data::Stitches; }

  void run(Packet& packet) const override {
    const auto start = std::chrono::steady_clock::now();
    // In the input's frame, in cm, as io.write_pattern writes it: a garment in
    // the body's frame lands on the body again.
    Pattern placed = *packet.pattern;
    Eigen::Isometry3d to_input = Eigen::Isometry3d::Identity();
    if (packet.to_training) to_input = input_motion_cm(Eigen::Affine3d(*packet.to_training));
    move_pattern(placed, to_input.linear(), to_input.translation());

    synth::PanelMeshOptions mesh_options;
    mesh_options.edge_cm = edge_cm_;
    // A panel whose outline cannot be meshed cannot be sewn either: the
    // pattern is still the prediction, and the fit check says why.
    std::optional<synth::PatternDrape> drape;
    std::string failure;
    try {
      drape.emplace(synth::drape_pattern(placed, body_.model().field, settings_, mesh_options));
      if (!drape->result.passed) failure = drape->result.failure;
    } catch (const PatternError& e) {
      failure = e.what();
    }
    packet.metrics["refit.sewn"] = failure.empty() ? 1 : 0;
    packet.metadata["refit.sewn"] = failure.empty() ? "yes" : "no: " + failure;
    if (!failure.empty()) {
      const std::string why = "refit: the pattern cannot be sewn: " + failure;
      if (must_sew_) throw StageError(why);
      packet.warnings.push_back(why);
    }
    if (drape && drape->result.finite) {
      const synth::PatternDrape& d = *drape;
      const Chamfer c = chamfer_to_input(packet, d, to_input);
      packet.metrics["refit.chamfer_cm"] = c.symmetric();
      packet.metrics["refit.input_to_draped_cm"] = c.a_to_b;
      packet.metrics["refit.draped_to_input_cm"] = c.b_to_a;
      char note[96];
      std::snprintf(note, sizeof note, "refit: %s, %.1f cm from the input (Chamfer)",
                    failure.empty() ? "sewn" : "not sewn", c.symmetric());
      packet.metadata["note.refit"] = note;
    }
    packet.metrics["refit.seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // Area-sampled both ways where the input is a mesh; its points where it is a cloud.
  Chamfer chamfer_to_input(const Packet& packet, const synth::PatternDrape& d,
                           const Eigen::Isometry3d& to_input) const {
    const Mesh draped = draped_mesh(d);
    const std::uint64_t seed = std::hash<std::string>{}(packet.id);
    const Eigen::MatrixX3f on_draped = sample_surface(draped, samples_, seed).points;
    Eigen::MatrixX3f on_input;
    if (packet.mesh && packet.mesh->faces.rows() > 0)
      on_input = sample_surface(*packet.mesh, samples_, seed + 1).points;
    else if (packet.cloud)
      on_input = cloud_points(*packet.cloud);
    else
      throw StageError("no input mesh or cloud to compare the draped pattern with");
    const Eigen::Matrix3f linear = to_input.linear().cast<float>();
    const Eigen::RowVector3f shift = to_input.translation().cast<float>().transpose();
    on_input = ((on_input * linear.transpose()).rowwise() + shift).eval();
    return chamfer_distance(on_input, on_draped);
  }
};

NT_REGISTER_STAGE(Refit, "post.refit",
                  "Fit check: sew and drape the predicted pattern on the body, and its Chamfer distance to the input");

}  // namespace nt
