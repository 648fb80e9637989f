// SPDX-License-Identifier: BSD-3-Clause
// The bodice: front and back of the torso, from the shoulders down to a hem or
// to the waist seam. The front is whole (top_front) or open down the middle
// (a jacket: top_front = right front, top_front_left = left front). Drawn in
// front view (x = world X, y = world Y height), so the body's left is +x.
#include <algorithm>
#include <cmath>

#include "garment/geometry.hpp"
#include "synth/component.hpp"

namespace nt::synth {
namespace {

using V2 = Eigen::Vector2d;

V2 mirror_x(const V2& p) { return {-p.x(), p.y()}; }

struct BodiceShape {
  double bottom_y, bottom_half;  // hem or waist line
  V2 armpit, shoulder, neck;     // left side points (x > 0)
  V2 armhole_control_front, armhole_control_back;
  double neck_depth_front, neck_depth_back, neck_curve, gap_half;
  bool open, neck_split, quarters;
};

V2 armhole_control(const V2& armpit, const V2& shoulder, double scoop) {
  return control_point(armpit, shoulder, V2(0.5, scoop));
}

BodiceShape shape_of(const ComponentInput& in) {
  const Landmarks& lm = in.landmarks;
  BodiceShape s;
  s.open = in.option("front") == "open";
  s.neck_split = in.option("neck") == "split";
  s.quarters = in.option("bottom") == "waist" && in.option("waist_seam") == "quarters";
  const double half_at_bust = (girth(lm.bust_width, lm.bust_depth) + in.param("bust_ease_cm")) / 4;
  s.armpit = {half_at_bust, lm.armpit_left.y() - in.param("armhole_drop_cm")};
  s.shoulder = {lm.shoulder_left.x() - in.param("shoulder_inset_cm"), lm.shoulder_left.y() + 1.0};
  s.neck = {std::min(in.param("neck_width_cm") / 2, s.shoulder.x() - 4), lm.neck_base.y() + 1.5};
  if (in.option("bottom") == "waist") {
    s.bottom_y = lm.waist_height + in.param("waist_shift_cm");
    s.bottom_half = (girth(lm.waist_width, lm.waist_depth) + in.param("waist_ease_cm")) / 4;
  } else {
    // Measured from the crotch, so that a top stays a top on any body.
    s.bottom_y = lm.crotch_height + in.param("hem_above_crotch_cm");
    s.bottom_half = half_at_bust + in.param("hem_flare_cm") / 2;
  }
  if (s.bottom_y > s.armpit.y() - 4)
    throw DesignError("bodice '" + in.name + "': the bottom (" + std::to_string(s.bottom_y) +
                      " cm high) is too close to the armpit (" + std::to_string(s.armpit.y()) + " cm)");
  s.armhole_control_front = armhole_control(s.armpit, s.shoulder, in.param("armhole_scoop_front"));
  s.armhole_control_back = armhole_control(s.armpit, s.shoulder, in.param("armhole_scoop_back"));
  s.neck_depth_front = in.param("neck_depth_front_cm");
  s.neck_depth_back = in.param("neck_depth_back_cm");
  s.neck_curve = in.param_or("neck_curve", 0.6);
  s.gap_half = s.open ? std::clamp(in.param("front_gap_cm"), 0.5, s.neck.x()) / 2 : 0;
  return s;
}

// The centre-front point of a neckline half at `depth` and the control point
// of the half from the neck point down to it (horizontal at the centre).
// `gap_half` is half the opening of an open front, 0 for a whole panel.
V2 neck_centre(const BodiceShape& s, double depth, double gap_half) { return {gap_half, s.neck.y() - depth}; }
V2 half_neck_control(const BodiceShape& s, double depth, double gap_half) {
  return {std::max(s.neck_curve * s.neck.x(), gap_half + 0.5), s.neck.y() - depth};
}

// A whole front or back panel, symmetric about x = 0.
Outline whole_outline(const BodiceShape& s, double depth, bool neck_split, const V2& armhole_ctrl) {
  Outline o({-s.bottom_half, s.bottom_y});
  if (s.quarters) {
    o.line_to({0, s.bottom_y}, "bottom_right").line_to({s.bottom_half, s.bottom_y}, "bottom_left");
  } else {
    o.line_to({s.bottom_half, s.bottom_y}, "bottom");
  }
  o.line_to(s.armpit, "side_left").curve_to(s.shoulder, armhole_ctrl, "armhole_left");
  o.line_to(s.neck, "shoulder_left");
  if (neck_split) {
    o.curve_to(neck_centre(s, depth, 0), half_neck_control(s, depth, 0), "neck_left");
    o.curve_to(mirror_x(s.neck), mirror_x(half_neck_control(s, depth, 0)), "neck_right");
  } else {
    o.curve_to(mirror_x(s.neck), {0, s.neck.y() - 2 * depth}, "neck");
  }
  o.line_to(mirror_x(s.shoulder), "shoulder_right");
  o.curve_to(mirror_x(s.armpit), mirror_x(armhole_ctrl), "armhole_right");
  o.close_line("side_right");
  return o;
}

// One half of an open front: the left (x > 0) or, mirrored, the right.
Outline open_front_outline(const BodiceShape& s, bool left) {
  const double depth = s.neck_depth_front;
  auto side = [&](const V2& p) { return left ? p : mirror_x(p); };
  const std::string suffix = left ? "_left" : "_right";
  // Counter-clockwise in front view either way: the left half runs from the
  // centre out along the bottom, the right half from the side in.
  if (left) {
    Outline o({s.gap_half, s.bottom_y});
    o.line_to({s.bottom_half, s.bottom_y}, "bottom_left").line_to(s.armpit, "side_left");
    o.curve_to(s.shoulder, s.armhole_control_front, "armhole_left").line_to(s.neck, "shoulder_left");
    o.curve_to(neck_centre(s, depth, s.gap_half), half_neck_control(s, depth, s.gap_half), "neck_left");
    o.close_line("centre_left");
    return o;
  }
  Outline o({-s.bottom_half, s.bottom_y});
  o.line_to(side({s.gap_half, s.bottom_y}), "bottom" + suffix);
  o.line_to(side(neck_centre(s, depth, s.gap_half)), "centre" + suffix);
  o.curve_to(side(s.neck), side(half_neck_control(s, depth, s.gap_half)), "neck" + suffix);
  o.line_to(side(s.shoulder), "shoulder" + suffix);
  o.curve_to(side(s.armpit), side(s.armhole_control_front), "armhole" + suffix);
  o.close_line("side" + suffix);
  return o;
}

Part build(const ComponentInput& in) {
  const Landmarks& lm = in.landmarks;
  const BodiceShape s = shape_of(in);
  const double z_front = lm.bust_center_z + lm.bust_depth / 2 + kLayoutGapCm;
  const double z_back = lm.bust_center_z - lm.bust_depth / 2 - kLayoutGapCm;
  const Frame front_frame{
      {0, 0, z_front}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const Frame back_frame{{0, 0, z_back}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};

  Part part;
  std::string front_left = "top_front", front_right = "top_front";
  if (s.open) {
    front_left = "top_front_left";
    part.panels.push_back(make_panel("top_front", open_front_outline(s, false)));
    part.panels.push_back(make_panel("top_front_left", open_front_outline(s, true)));
  } else {
    part.panels.push_back(
        make_panel("top_front", whole_outline(s, s.neck_depth_front, s.neck_split, s.armhole_control_front)));
  }
  for (auto& p : part.panels) place(p, front_frame);
  part.panels.push_back(
      make_panel("top_back", whole_outline(s, s.neck_depth_back, s.neck_split, s.armhole_control_back)));
  place(part.panels.back(), back_frame);

  for (const std::string side : {"left", "right"}) {
    const std::string& front = side == "left" ? front_left : front_right;
    for (const std::string seam : {"shoulder_", "side_"})
      part.stitches.push_back({{front, seam + side}, {"top_back", seam + side}});
  }
  part.interfaces["armholes"] = {"arm_halves",
                                 {{front_left, "armhole_left"},
                                  {"top_back", "armhole_left"},
                                  {front_right, "armhole_right"},
                                  {"top_back", "armhole_right"}}};
  if (s.neck_split)
    part.interfaces["neck"] = {"neck_halves",
                               {{front_left, "neck_left"},
                                {"top_back", "neck_left"},
                                {front_right, "neck_right"},
                                {"top_back", "neck_right"}}};
  if (in.option("bottom") == "waist") {
    if (s.quarters)
      part.interfaces["waist"] = {"quarters",
                                  {{front_right, "bottom_right"},
                                   {front_left, "bottom_left"},
                                   {"top_back", "bottom_left"},
                                   {"top_back", "bottom_right"}}};
    else if (!s.open)
      part.interfaces["waist"] = {"front_back", {{"top_front", "bottom"}, {"top_back", "bottom"}}};
  }
  return part;
}

std::string layout(const std::string& iface, const std::map<std::string, std::string>& o) {
  if (iface == "armholes") return "arm_halves";
  if (iface == "neck") return o.at("neck") == "split" ? "neck_halves" : "";
  if (iface == "waist" && o.at("bottom") == "waist") {
    if (o.at("waist_seam") == "quarters") return "quarters";
    return o.at("front") == "whole" ? "front_back" : "";
  }
  return "";
}

}  // namespace

ComponentKind bodice_kind() {
  ComponentKind k;
  k.name = "bodice";
  k.summary = "front (whole or open) and back of the torso, to a hem or a waist seam";
  k.params = {"bust_ease_cm",       "shoulder_inset_cm", "neck_width_cm",       "neck_depth_front_cm",
              "neck_depth_back_cm", "armhole_drop_cm",   "armhole_scoop_front", "armhole_scoop_back"};
  k.optional_params = {{"neck_curve", 0.6}};
  k.params_for_option = {{"front", "open", {"front_gap_cm"}},
                         {"bottom", "hem", {"hem_above_crotch_cm", "hem_flare_cm"}},
                         {"bottom", "waist", {"waist_shift_cm", "waist_ease_cm"}}};
  k.options = {{"front", {"whole", "open"}},
               {"neck", {"whole", "split"}},
               {"bottom", {"hem", "waist"}},
               {"waist_seam", {"front_back", "quarters"}}};
  k.layout = layout;
  k.build = build;
  return k;
}

}  // namespace nt::synth
