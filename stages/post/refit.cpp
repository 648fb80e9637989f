// SPDX-License-Identifier: BSD-3-Clause
// post.refit: the fit check. The predicted pattern is sewn and draped on the
// body by the project's simulator (synth/pattern_drape.hpp), as
// configs/drape_patterns.yaml would, and the draped garment is compared with
// the input (symmetric Chamfer distance, cm). The pattern is not changed.
// Where the input is not in the body's frame (a scanner's origin), the
// garment is first placed on the body where its surface fits best
// (synth/body_fit.hpp), and checked there.
#include "garment/errors.hpp"
#include "garment/mesh_sampling.hpp"
#include "garment/placement.hpp"
#include "pipeline/registry.hpp"
#include "garment/alignment.hpp"
#include "scan/sampling.hpp"
#include "scan/scan_io.hpp"
#include "stages/synth/body_option.hpp"
#include "stages/synth/draped_mesh.hpp"
#include "synth/body_fit.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace nt {

class Refit : public Stage {
  double edge_cm_ = 1.75;
  int samples_ = 5000;
  bool must_sew_ = false;
  std::string place_ = "auto";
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
    p.add_choice("place", &place_, "auto", {"auto", "as_given", "on_body"},
                 "Where the garment is draped: as_given (the input's frame is the body's), on_body (where its surface "
                 "fits the body best), auto (as given where the input already lies on the body, else on_body)");
    body_.declare(p);
  }
  void prepare() override { body_.model(); }
  Needs needs() const override { return Data::Stitches; }

  void run(Packet& packet) const override {
    // In the input's frame, in cm, as io.write_pattern writes it, where that is
    // the body's; else shifted from the networks' frame to where it fits the body.
    // The input's surface, for the fit on the body and the Chamfer distance.
    const Eigen::MatrixX3f on_input = input_points(packet);
    const Eigen::Isometry3d to_input = placement(packet, on_input);
    Pattern placed = *packet.pattern;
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
      packet.warnings.push_back({name(), why});
    }
    if (drape && drape->result.finite) {
      const synth::PatternDrape& d = *drape;
      const Chamfer c = chamfer_to_input(packet, d, on_input, to_input);
      packet.metrics["refit.chamfer_cm"] = c.symmetric();
      packet.metrics["refit.input_to_draped_cm"] = c.a_to_b;
      packet.metrics["refit.draped_to_input_cm"] = c.b_to_a;
      char note[96];
      std::snprintf(note, sizeof note, "refit: %s, %.1f cm from the input (Chamfer)",
                    failure.empty() ? "sewn" : "not sewn", c.symmetric());
      packet.metadata["note.refit"] = note;
    }
  }

  // The motion from the networks' frame to the frame the garment is draped
  // in; says which in the packet's metadata "refit.placed" (and, where the fit
  // ran, its metrics refit.fit_cost_cm and refit.fit_off_given_cm).
  Eigen::Isometry3d placement(Packet& packet, const Eigen::MatrixX3f& points) const {
    Eigen::Isometry3d given = Eigen::Isometry3d::Identity();
    if (packet.to_training) given = input_motion_cm(Eigen::Affine3d(*packet.to_training));
    if (place_ == "as_given") {
      packet.metadata["refit.placed"] = "as given (place: as_given)";
      return given;
    }
    const synth::BodyFit fit = synth::fit_on_body(points, body_.model().field);
    packet.metrics["refit.fit_cost_cm"] = fit.cost;
    // As given, the input must be turned as the body is (Y up, facing +Z, to
    // within a degree) and lie where its surface fits the body best, give or
    // take what a loose garment leaves open (the test set's worst: 4.8 cm).
    const double turned_deg = Eigen::AngleAxisd(given.linear()).angle() * 180 / M_PI;
    if (turned_deg < 1) {
      const double off = (fit.shift - given.translation()).norm();
      packet.metrics["refit.fit_off_given_cm"] = off;
      if (place_ == "auto" && off < kNearFitCm) {
        packet.metadata["refit.placed"] = "as given (the input lies on the body)";
        return given;
      }
    }
    // One decimal, and no "-0.0".
    auto cm = [](double v) { return std::round(v * 10) / 10 + 0.0; };
    char note[160];
    std::snprintf(note, sizeof note, "on the body: the networks' frame shifted by (%.1f, %.1f, %.1f) cm",
                  cm(fit.shift.x()), cm(fit.shift.y()), cm(fit.shift.z()));
    packet.metadata["refit.placed"] = note;
    return Eigen::Isometry3d(Eigen::Translation3d(fit.shift));
  }
  // The input's surface in the networks' frame: area-sampled where it is a
  // mesh, its points where it is a cloud.
  Eigen::MatrixX3f input_points(const Packet& packet) const {
    const std::uint64_t seed = std::hash<std::string>{}(packet.id);
    if (packet.mesh && packet.mesh->faces.rows() > 0) return sample_surface(*packet.mesh, samples_, seed).points;
    if (packet.cloud) return cloud_points(*packet.cloud);
    throw StageError("no input mesh or cloud to place and compare the draped pattern with");
  }
  // How far from where its surface fits the body best an upright input may
  // lie and still be taken to be on the body already, cm.
  static constexpr double kNearFitCm = 6.0;

  // Area-sampled both ways where the input is a mesh; its points where it is a cloud.
  Chamfer chamfer_to_input(const Packet& packet, const synth::PatternDrape& d, const Eigen::MatrixX3f& on_input,
                           const Eigen::Isometry3d& to_input) const {
    const Mesh draped = draped_mesh(d);
    const std::uint64_t seed = std::hash<std::string>{}(packet.id);
    const Eigen::MatrixX3f on_draped = sample_surface(draped, samples_, seed).points;
    const Eigen::Matrix3f linear = to_input.linear().cast<float>();
    const Eigen::RowVector3f shift = to_input.translation().cast<float>().transpose();
    return chamfer_distance(((on_input * linear.transpose()).rowwise() + shift).eval(), on_draped);
  }
};

NT_REGISTER_STAGE(Refit, "post.refit",
                  "Fit check: sew and drape the predicted pattern on the body, and its Chamfer distance to the input");

}  // namespace nt
