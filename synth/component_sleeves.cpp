// SPDX-License-Identifier: BSD-3-Clause
// Sleeves: each arm is a front and a back half (sleeve_lf / sleeve_lb on the
// left arm, sleeve_rf / sleeve_rb on the right), sewn along the top and under
// the arm, their caps sewn into the bodice armholes. Drawn along the arm: u
// from the shoulder towards the wrist, v across it (up), cap at u = 0.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "garment/geometry.hpp"
#include "synth/component.hpp"

namespace nt::synth {
namespace {

using V2 = Eigen::Vector2d;

// The cap is the only curved edge; its curvature is solved so that the cap is
// exactly as long as the armhole edge it is sewn to. Both halves share every
// vertex, so the top and under-arm seams match by construction.
NamedPanel sleeve_half(const std::string& name, double length, double cuff, const V2& armpit, double cap_cm) {
  const V2 top(0, 0);
  const double cy = curvature_for_length(armpit, top, cap_cm, 1.0, "sleeve '" + name + "' cap");
  Outline o(top);
  o.line_to({length, 0}, "top_seam").line_to({length, -cuff}, "cuff").line_to(armpit, "under_seam");
  o.close_curve(control_point(armpit, top, V2(0.5, cy)), "cap");
  return make_panel(name, o);
}

Part build(const ComponentInput& in) {
  const Seam* armholes = in.seam("armholes");
  if (armholes == nullptr || armholes->lengths_cm.size() != 4)
    throw DesignError("sleeves '" + in.name + "': need the 4 armhole edges of a bodice");
  const Landmarks& lm = in.landmarks;
  const double front_cap = armholes->lengths_cm[0], back_cap = armholes->lengths_cm[1];

  // The armpit vertex: the chord from the shoulder is a fixed share of the
  // shorter armhole, so both caps can reach their armhole by curving.
  const double chord = in.param("cap_chord_ratio") * std::min(front_cap, back_cap);
  const double half_width = std::min(in.param("bicep_width_cm") / 2, 0.9 * chord);
  const double cap_depth = std::sqrt(chord * chord - half_width * half_width);
  const V2 armpit(cap_depth, -half_width);
  const double length = std::max(in.param("length_cm"), cap_depth + 4);
  const double cuff = std::min(in.param("cuff_width_cm") / 2, half_width);

  Part part;
  NamedPanel lf = sleeve_half("sleeve_lf", length, cuff, armpit, front_cap);
  NamedPanel lb = sleeve_half("sleeve_lb", length, cuff, armpit, back_cap);

  const Eigen::Vector3d along = lm.arm_direction_left.normalized();
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(along).normalized();
  const Eigen::Vector3d out = along.cross(across);
  // The cap and the armpit vertex reach back towards the body; the sleeve slides
  // out along the arm until no part of it is over the torso (where it would sit
  // inside the body), whatever the arm angle.
  double inner_x = 0;  // lowest x of the panel, relative to the shoulder, over the cap and the armpit
  for (const auto& q : sample_edge(lf.panel, lf.edge("cap"), 33))
    inner_x = std::min(inner_x, (q.x() * along + q.y() * across).x());
  const double clear_x = lm.bust_width / 2 + 1.0 - lm.shoulder_left.x();
  const double slide = std::max(0.0, (clear_x - inner_x) / std::max(along.x(), 0.3));
  const Eigen::Vector3d top = lm.shoulder_left + Eigen::Vector3d(0, 1, 0) + slide * along;
  // The panels run straight along the mean arm direction, but the arm bends
  // forward at the elbow: each half stands off the farthest of the arm's
  // joints on its side (arm radius + gap), so that none starts inside the arm.
  const double off = 4.0 + kLayoutGapCm;  // arm radius + gap
  double front_off = off, back_off = off;
  for (const Eigen::Vector3d& joint : {lm.elbow_left, lm.wrist_left}) {
    const double d = (joint - top).dot(out);
    front_off = std::max(front_off, d + off);
    back_off = std::max(back_off, off - d);
  }
  place(lf, Frame{top + front_off * out, along, across, out});
  place(lb, Frame{top - back_off * out, along, across, -out});
  NamedPanel rf = mirrored_left_right(lf, "sleeve_rf");
  NamedPanel rb = mirrored_left_right(lb, "sleeve_rb");

  for (const auto& [f, b] : {std::pair{"sleeve_lf", "sleeve_lb"}, std::pair{"sleeve_rf", "sleeve_rb"}})
    for (const std::string seam : {"top_seam", "under_seam"}) part.stitches.push_back({{f, seam}, {b, seam}});
  part.panels = {lf, lb, rf, rb};
  part.interfaces["armholes"] = {
      "arm_halves", {{"sleeve_lf", "cap"}, {"sleeve_lb", "cap"}, {"sleeve_rf", "cap"}, {"sleeve_rb", "cap"}}};
  return part;
}

}  // namespace

ComponentKind sleeves_kind() {
  ComponentKind k;
  k.name = "sleeves";
  k.summary = "two sleeves of a front and a back half each, set into the bodice armholes";
  k.params = {"length_cm", "bicep_width_cm", "cuff_width_cm", "cap_chord_ratio"};
  k.layout = [](const std::string& iface, const std::map<std::string, std::string>&) {
    return iface == "armholes" ? std::string("arm_halves") : std::string();
  };
  k.needs_partner = {"armholes"};
  k.build = build;
  return k;
}

}  // namespace nt::synth
