// SPDX-License-Identifier: BSD-3-Clause
// io.write_pattern: the pattern as specification.json and SVG, and, to look at
// it against the input: the panels placed in 3D (OBJ), the input points
// coloured by the attention that built each panel (PLY), and a short summary.
#include "cutting/dxf.hpp"
#include "cutting/pdf.hpp"
#include "garment/alignment.hpp"
#include "garment/atomic_file.hpp"
#include "garment/geometry.hpp"
#include "garment/placement.hpp"
#include "garment/specification.hpp"
#include "garment/svg.hpp"
#include "garment/validate.hpp"
#include "pipeline/registry.hpp"
#include "stages/io/output_file.hpp"
#include "scan/panel_triangles.hpp"
#include "scan/ply_file.hpp"

#include <nlohmann/json.hpp>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <sstream>

namespace nt {
namespace fs = std::filesystem;
namespace {

// Class colours: hues spaced by the golden angle, the same for a class in every file.
Eigen::Vector3f class_colour(int index) {
  const float h = std::fmod(float(index) * 137.508f, 360.f) / 60.f, s = 0.75f, v = 0.9f;
  const float c = v * s, x = c * (1 - std::fabs(std::fmod(h, 2.f) - 1)), m = v - c;
  const int sector = int(h) % 6;
  const Eigen::Vector3f rgb[] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  return rgb[sector] + Eigen::Vector3f::Constant(m);
}

// Panels as faces (and their outlines as lines), grouped by panel.
std::string panels_obj(const Pattern& pattern, const Eigen::Affine3d& to_output) {
  std::ostringstream s;
  s.precision(6);
  s << "# " << pattern.panels.size() << " panels of " << pattern.name << ", placed in 3D (cm)\n";
  int base = 1;
  for (const Panel& panel : pattern.panels) {
    if (panel.edges.size() < 2) continue;
    const PanelPolygon cut = triangulate_panel(panel);
    const auto& polygon = cut.outline;
    s << "g " << panel.name << "\n";
    for (const auto& p : polygon) {
      const Eigen::Vector3d v = to_output * to_world(panel, p);
      s << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    }
    for (const auto& t : cut.triangles) s << "f " << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
    s << "l";
    for (int i = 0; i <= int(polygon.size()); ++i) s << " " << base + i % int(polygon.size());
    s << "\n";
    base += int(polygon.size());
  }
  return s.str();
}

std::string summary_json(const Pattern& pattern, const Packet& packet, const std::string& frame) {
  nlohmann::json panels = nlohmann::json::array();
  for (const Panel& p : pattern.panels) {
    int curved = 0;
    for (const Edge& e : p.edges) curved += e.curved;
    panels.push_back({{"name", p.name}, {"class", p.panel_class}, {"edges", p.edges.size()}, {"curved_edges", curved}});
  }
  nlohmann::json j = {{"input", packet.source.string()},     {"panel_count", pattern.panels.size()}, {"panels", panels},
                      {"stitches", pattern.stitches.size()}, {"open_loops", packet.open_loops},      {"frame", frame}};
  for (const auto& [key, value] : packet.metadata) j["metadata"][key] = value;
  for (const auto& [key, value] : packet.metrics) j["metrics"][key] = value;  // refit.chamfer_cm, say
  if (packet.to_training) {  // row by row
    const Eigen::Matrix4d& m = *packet.to_training;
    for (int r = 0; r < 4; ++r) j["to_training"].push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  }
  for (const Warning& w : packet.warnings) j["warnings"].push_back(w.text);
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";  // file names need not be UTF-8
}

}  // namespace

class WritePattern : public Stage {
  std::vector<std::string> formats_;
  std::string source_, frame_;
  bool required_ = true;
  double seam_allowance_cm_ = 1, hem_allowance_cm_ = 1, chord_tolerance_mm_ = 0.1;
  bool notches_ = true;
  std::string paper_;

  void declare(Params& p) override {
    p.add("formats", &formats_, {"json", "svg"},
          "What to write: json (specification.json), svg (pattern.svg), dxf (pattern.dxf: DXF-AAMA for pattern "
          "CAD, in mm), pdf (pattern.pdf: tiled pages to print at 1:1, with a test square and an overview), obj "
          "(panels.obj: the panels placed in 3D), attention (attention.ply: the input points coloured by panel "
          "attention), summary (summary.json)")
        .choices({"json", "svg", "dxf", "pdf", "obj", "attention", "summary"});
    p.add_choice("paper", &paper_, "a4", {"a4", "letter"}, "Paper of the tiled PDF");
    p.add("seam_allowance", &seam_allowance_cm_, 1.0,
          "Seam allowance of stitched edges, cm: the cut line drawn this far outside the sew line in the SVG and "
          "DXF (0: none)")
        .range(0, 10);
    p.add("hem_allowance", &hem_allowance_cm_, 1.0, "Allowance of edges of no stitch (hems, openings), cm")
        .range(0, 10);
    p.add("chord_tolerance", &chord_tolerance_mm_, 0.1,
          "Curves written as polylines (DXF): farthest a chord may lie from its curve, mm")
        .range(0.001, 10);
    p.add("notches", &notches_, true,
          "Notches at both ends of every stitched edge and at the middle of those longer than 15 cm");
    p.add_choice("source", &source_, "auto", {"auto", "prediction", "truth"},
                 "Which pattern: the prediction, the ground truth, or auto (the prediction when there is one)");
    p.add_choice("frame", &frame_, "input", {"input", "training"},
                 "Frame of the outputs: the input file's (undoing pcl.align; specification.json stays in cm), or "
                 "the networks' own (centred on the input)");
    p.add("required", &required_, true,
          "An input without such a pattern is an error; false: write nothing for it and add a warning");
  }
  Needs needs() const override { return Needs::one_of(Data::Panels | Data::Truth); }

  CuttingOptions cutting() const {
    CuttingOptions c;
    c.seam_allowance_cm = seam_allowance_cm_;
    c.hem_allowance_cm = hem_allowance_cm_;
    c.chord_tolerance_cm = chord_tolerance_mm_ / 10;
    c.notches = notches_;
    return c;
  }

  void run(Packet& packet) const override {
    const Pattern* pattern = nullptr;
    if (source_ != "truth" && packet.pattern)
      pattern = &*packet.pattern;
    else if (source_ != "prediction" && packet.truth)
      pattern = &*packet.truth;
    if (!pattern) {
      const std::string why = "no " + (source_ == "auto" ? std::string("predicted or ground-truth") : source_) +
                              " pattern to write (no prediction stage, and no specification.json beside the input)";
      if (required_) throw StageError(why);
      packet.warnings.push_back({name(), why});
      return;
    }
    // The truth is read in the input's frame already; a prediction is in the networks'.
    const bool predicted = packet.pattern && pattern == &*packet.pattern;
    validate(*pattern, predicted ? "the predicted pattern" : "the pattern");
    std::optional<Eigen::Affine3d> alignment;
    if (packet.to_training) alignment = Eigen::Affine3d(*packet.to_training);
    const bool to_input = frame_ == "input" && alignment && predicted;
    const Eigen::Affine3d to_output = to_input ? alignment->inverse() : Eigen::Affine3d::Identity();
    // The pattern in cm in the input's frame: a prediction for a garment in the
    // body's frame lands on the body again (and drapes there).
    Pattern placed = *pattern;
    if (to_input) {
      const Eigen::Isometry3d back = input_motion_cm(*alignment);
      move_pattern(placed, back.linear(), back.translation());
    }
    for (const auto& f : formats_) {
      if (f == "json") write_specification(placed, output_file(packet, "specification.json"));
      if (f == "svg") {
        const CuttingOptions options = cutting();
        write_svg(*pattern, output_file(packet, "pattern.svg"), &options);
      }
      if (f == "dxf") write_dxf_aama(*pattern, cutting(), output_file(packet, "pattern.dxf"));
      if (f == "pdf") {
        PdfOptions pdf;
        pdf.paper = paper_;
        write_tiled_pdf(*pattern, cutting(), pdf, output_file(packet, "pattern.pdf"));
      }
      if (f == "obj") write_file_atomic(output_file(packet, "panels.obj"), panels_obj(*pattern, to_output));
      if (f == "summary")
        write_file_atomic(output_file(packet, "summary.json"), summary_json(*pattern, packet, frame_));
      if (f == "attention") write_attention(packet, to_output);
    }
  }

  void write_attention(Packet& packet, const Eigen::Affine3d& to_output) const {
    if (!packet.cloud || packet.attention.rows() == 0 ||
        packet.attention.rows() != Eigen::Index(packet.cloud->size())) {
      packet.warnings.push_back({name(), "no attention.ply: " + std::string(packet.attention.rows() == 0
                                                                                ? "the model gives no per-point attention"
                                                                                : "the cloud changed after nn.encode")});
      return;
    }
    pcl::PointCloud<pcl::PointXYZRGB> coloured;
    for (Eigen::Index i = 0; i < packet.attention.rows(); ++i) {
      Eigen::Vector3f rgb = Eigen::Vector3f::Zero();
      for (Eigen::Index c = 0; c < packet.attention.cols(); ++c) rgb += packet.attention(i, c) * class_colour(int(c));
      const auto& p = (*packet.cloud)[size_t(i)];
      const Eigen::Vector3d v = to_output * Eigen::Vector3d(p.x, p.y, p.z);
      pcl::PointXYZRGB q(std::uint8_t(255 * std::min(1.f, rgb.x())), std::uint8_t(255 * std::min(1.f, rgb.y())),
                         std::uint8_t(255 * std::min(1.f, rgb.z())));
      q.x = float(v.x()), q.y = float(v.y()), q.z = float(v.z());
      coloured.push_back(q);
    }
    write_ply_atomic(coloured, output_file(packet, "attention.ply"), true);
  }
};

NT_REGISTER_STAGE(
    WritePattern, "io.write_pattern",
    "Write the pattern (specification.json, SVG), its panels in 3D (OBJ), attention colours (PLY), a summary");

}  // namespace nt
