// SPDX-License-Identifier: BSD-3-Clause
// Pants: each leg a front and a back panel (pant_front_left, pant_back_left,
// and the right-leg mirrors), sewn at the outer side (two edges: over the hip,
// then down the leg), along the inseam, and at the crotch between the legs.
// Drawn in front view, x = world X, y = height; the left leg is at x > 0.
#include <algorithm>
#include <cmath>

#include "garment/geometry.hpp"
#include "synth/component.hpp"

namespace nt::synth {
namespace {

using V2 = Eigen::Vector2d;

struct LegShape {
  double top_y, hip_y, crotch_y, hem_y;
  double side_x, hip_x, hem_out_x;  // shared by front and back: the side seams match
  double crotch_curve;
};

// One panel of the left leg. The inseam runs from the inner hem to the crotch
// point; front and back inseams are translates of each other (same length).
Outline leg_outline(const LegShape& s, double top_cm, double extension, double inseam_dx) {
  const V2 centre_top(s.side_x - top_cm, s.top_y);
  const V2 crotch(centre_top.x() - extension, s.crotch_y);
  const V2 inner_hem(crotch.x() + inseam_dx, s.hem_y);
  Outline o(inner_hem);
  o.line_to({s.hem_out_x, s.hem_y}, "hem");
  o.line_to({s.hip_x, s.hip_y}, "side_lower");
  o.curve_to({s.side_x, s.top_y}, {s.hip_x, 0.5 * (s.top_y + s.hip_y)}, "side_upper");
  o.line_to(centre_top, "top");
  o.curve_to(crotch, {centre_top.x(), crotch.y() + s.crotch_curve * (centre_top.y() - crotch.y())}, "crotch");
  o.close_line("inseam");
  return o;
}

Part build(const ComponentInput& in) {
  const Landmarks& lm = in.landmarks;
  double front_cm = (girth(lm.waist_width, lm.waist_depth) + in.param("waist_ease_cm")) / 4, back_cm = front_cm;
  LegShape s;
  s.top_y = lm.waist_height + in.param_or("top_shift_cm", 0);
  if (const Seam* waist = in.seam("waist")) {
    const auto& l = waist->lengths_cm;
    if (std::abs(l.at(0) - l.at(1)) > 1e-9 * l[1] || std::abs(l.at(2) - l.at(3)) > 1e-9 * l[2])
      throw DesignError("pants '" + in.name + "': the left and right waist seams differ");
    front_cm = l[1];
    back_cm = l[2];
    s.top_y = waist->height_cm;
  }
  s.side_x = std::max(front_cm, back_cm);
  s.hip_y = std::min(lm.hip_height, s.top_y - 5);
  s.hip_x = std::max((girth(lm.hip_width, lm.hip_depth) + in.param("hip_ease_cm")) / 4, s.side_x);
  s.crotch_y = std::min(lm.crotch_height - in.param("crotch_drop_cm"), s.hip_y - 4);
  s.hem_y = std::max(s.top_y - in.param("length_cm"), 1.0);
  if (s.hem_y > s.crotch_y - 10) throw DesignError("pants '" + in.name + "': legs shorter than 10 cm below the crotch");
  s.hem_out_x = s.hip_x - in.param("side_taper_cm");
  s.crotch_curve = in.param("crotch_curve");

  const double front_ext = in.param("front_ext_cm"), back_ext = std::max(in.param("back_ext_cm"), front_ext);
  const double front_crotch_x = s.side_x - front_cm - front_ext, back_crotch_x = s.side_x - back_cm - back_ext;
  // The inner hems stay 1 cm off the centre so that the legs do not overlap.
  const double widest = s.hem_out_x - 1 - std::max(0.0, front_crotch_x - back_crotch_x);
  const double leg = std::min(in.param("leg_width_cm"), widest);
  if (leg < 8) throw DesignError("pants '" + in.name + "': no room for legs (hips too narrow for the crotch)");
  const double inseam_dx = s.hem_out_x - leg - front_crotch_x;

  NamedPanel front = make_panel("pant_front_left", leg_outline(s, front_cm, front_ext, inseam_dx));
  NamedPanel back = make_panel("pant_back_left", leg_outline(s, back_cm, back_ext, inseam_dx));
  const double z = lm.hip_depth / 2 + kLayoutGapCm;
  // The legs stand apart: the panels turn about the leg's top (its centre at
  // the crotch) towards the ankle, so that the lower leg of the pants lies
  // over the body's leg and its side seam and inseam close beside the leg,
  // not across it.
  const Eigen::Vector2d pivot(lm.hip_width / 4, s.crotch_y);
  const double tilt = std::atan2(lm.ankle_left.x() - pivot.x(), pivot.y() - lm.ankle_height);
  const Eigen::Vector3d u(std::cos(tilt), std::sin(tilt), 0), v(-std::sin(tilt), std::cos(tilt), 0);
  const Eigen::Vector3d turned_origin = Eigen::Vector3d(pivot.x(), pivot.y(), 0) - pivot.x() * u - pivot.y() * v;
  place(front, Frame{turned_origin + Eigen::Vector3d(0, 0, lm.hip_center_z + z), u, v, Eigen::Vector3d::UnitZ()});
  place(back, Frame{turned_origin + Eigen::Vector3d(0, 0, lm.hip_center_z - z), u, v, -Eigen::Vector3d::UnitZ()});
  NamedPanel front_right = mirrored_left_right(front, "pant_front_right");
  NamedPanel back_right = mirrored_left_right(back, "pant_back_right");
  // The crotch extensions of the two legs overlap in front view: the right leg
  // sits 1 cm further out so that the initial layout does not intersect itself.
  front_right.panel.translation.z() += 1.0;
  back_right.panel.translation.z() -= 1.0;

  Part part;
  part.panels = {front, back, front_right, back_right};
  for (const std::string side : {"left", "right"})
    for (const std::string seam : {"side_upper", "side_lower", "inseam"})
      part.stitches.push_back({{"pant_front_" + side, seam}, {"pant_back_" + side, seam}});
  for (const std::string part_name : {"pant_front", "pant_back"})
    part.stitches.push_back({{part_name + "_left", "crotch"}, {part_name + "_right", "crotch"}});
  part.interfaces["waist"] = {
      "quarters",
      {{"pant_front_right", "top"}, {"pant_front_left", "top"}, {"pant_back_left", "top"}, {"pant_back_right", "top"}}};
  return part;
}

}  // namespace

ComponentKind pants_kind() {
  ComponentKind k;
  k.name = "pants";
  k.summary = "pants of four panels, front and back of each leg";
  k.params = {"length_cm",      "waist_ease_cm", "hip_ease_cm", "leg_width_cm", "side_taper_cm",
              "crotch_drop_cm", "front_ext_cm",  "back_ext_cm", "crotch_curve"};
  k.optional_params = {{"top_shift_cm", 0}};
  k.layout = [](const std::string& iface, const std::map<std::string, std::string>&) {
    return iface == "waist" ? std::string("quarters") : std::string();
  };
  k.build = build;
  return k;
}

}  // namespace nt::synth
