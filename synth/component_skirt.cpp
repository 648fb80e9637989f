// SPDX-License-Identifier: BSD-3-Clause
// A gored skirt of 2, 4 or 8 identical panels around the body, each sewn to
// its neighbours at the sides (two edges each: over the hip, then down to the
// hem). Each gore is drawn upright with its top centre at the origin: x along
// the waist (+x towards the next gore, counter-clockwise seen from above), y up.
// The hem curves like the arc of a circle around the gores' common apex.
#include <algorithm>
#include <cmath>

#include "garment/geometry.hpp"
#include "synth/component.hpp"

namespace nt::synth {
namespace {

using V2 = Eigen::Vector2d;

const std::vector<std::string>& gore_names(int count) {
  static const std::vector<std::string> two{"skirt_front", "skirt_back"};
  static const std::vector<std::string> four{"skirt_front", "skirt_left", "skirt_back", "skirt_right"};
  static const std::vector<std::string> eight{"skirt_front", "skirt_front_left", "skirt_left",  "skirt_back_left",
                                              "skirt_back",  "skirt_back_right", "skirt_right", "skirt_front_right"};
  return count == 2 ? two : count == 4 ? four : eight;
}

struct Gore {
  double top_half, hem_half, length, hip_half, hip_depth;
};

Outline gore_outline(const Gore& g) {
  const V2 hem_minus(-g.hem_half, -g.length), hem_plus(g.hem_half, -g.length), top_plus(g.top_half, 0);
  Outline o(hem_minus);
  // Hem sag of the circle about the apex where the straight sides would meet.
  double sag = 0;
  if (g.hem_half > g.top_half * 1.01) {
    const double apex = g.length * g.top_half / (g.hem_half - g.top_half);
    const double radius = std::hypot(g.length + apex, g.hem_half);
    sag = std::min(radius - (g.length + apex), 0.3 * g.length);
  }
  if (sag > 0.1)
    o.curve_to(hem_plus, {0, -g.length - 2 * sag}, "hem");
  else
    o.line_to(hem_plus, "hem");
  // Each side: straight from the hem up to the hip point, then a curve into
  // the waist, vertical at the hip. Where the straight side already clears the
  // hips the hip point lies on it and the upper part is straight too.
  const double hip_depth = std::clamp(g.hip_depth, 3.0, g.length - 5);
  const double t = hip_depth / g.length;
  const double straight_at_hip = g.top_half + (g.hem_half - g.top_half) * t;
  const bool fitted = g.hip_half > straight_at_hip + 0.1;
  const V2 hip(fitted ? g.hip_half : straight_at_hip, -hip_depth);
  const V2 hip_control(hip.x(), -0.5 * hip_depth);
  o.line_to(hip, "side_lower_plus");
  if (fitted)
    o.curve_to(top_plus, hip_control, "side_upper_plus");
  else
    o.line_to(top_plus, "side_upper_plus");
  o.line_to({-g.top_half, 0}, "top");
  if (fitted)
    o.curve_to({-hip.x(), hip.y()}, {-hip_control.x(), hip_control.y()}, "side_upper_minus");
  else
    o.line_to({-hip.x(), hip.y()}, "side_upper_minus");
  o.close_line("side_lower_minus");
  return o;
}

Part build(const ComponentInput& in) {
  const Landmarks& lm = in.landmarks;
  const int count = std::stoi(in.option("panels"));
  double top_cm = (girth(lm.waist_width, lm.waist_depth) + in.param("waist_ease_cm")) / count;
  double top_y = lm.waist_height + in.param_or("top_shift_cm", 0);
  if (const Seam* waist = in.seam("waist")) {
    const auto& l = waist->lengths_cm;
    if (std::abs(l.at(0) - l.at(1)) > 1e-9 * l.at(0))
      throw DesignError("skirt '" + in.name + "': the front and back waist seams differ (" + std::to_string(l[0]) +
                        " and " + std::to_string(l[1]) + " cm)");
    top_cm = l[0];
    top_y = waist->height_cm;
  }
  Gore g;
  g.top_half = top_cm / 2;
  g.hem_half = g.top_half * in.param("hem_ratio");
  g.length = in.param("length_cm");
  g.hip_half = (girth(lm.hip_width, lm.hip_depth) + in.param("hip_ease_cm")) / count / 2;
  g.hip_depth = top_y - lm.hip_height;
  const Outline outline = gore_outline(g);

  Part part;
  const auto& names = gore_names(count);
  // The gores stand on an ellipse around the hips, tilted out like the faces
  // of a pyramid so that neighbours do not cut into each other: the distance
  // from the axis at each level is at least that of a regular N-gon of the
  // gore's width there (a flat front and back never meet).
  const double a = lm.hip_width / 2 + kLayoutGapCm, b = lm.hip_depth / 2 + kLayoutGapCm;
  const double apothem_per_width = count > 2 ? 0.5 / std::tan(M_PI / count) : 0.0;
  for (int i = 0; i < count; ++i) {
    const double theta = 2 * M_PI * i / count;  // 0 = front, pi / 2 = the body's left
    const Eigen::Vector3d normal(std::sin(theta), 0, std::cos(theta));
    const Eigen::Vector3d along(std::cos(theta), 0, -std::sin(theta));
    const double on_ellipse = a * b / std::hypot(b * normal.x(), a * normal.z());
    const double top_r = std::max(on_ellipse, 2 * g.hip_half * apothem_per_width + 0.5);
    const double hem_r = std::max(top_r, 2 * g.hem_half * apothem_per_width + 0.5);
    const double tilt = std::asin(std::min(0.9, (hem_r - top_r) / g.length));
    const Eigen::Vector3d up_the_gore = std::cos(tilt) * Eigen::Vector3d::UnitY() - std::sin(tilt) * normal;
    const Eigen::Vector3d facing = std::cos(tilt) * normal + std::sin(tilt) * Eigen::Vector3d::UnitY();
    NamedPanel gore = make_panel(names[i], outline);
    const Eigen::Vector3d axis(0, top_y, lm.hip_center_z);
    place(gore, Frame{axis + top_r * normal, along, up_the_gore, facing});
    part.panels.push_back(gore);
    for (const std::string seam : {"side_upper_", "side_lower_"})
      part.stitches.push_back({{names[i], seam + "plus"}, {names[(i + 1) % count], seam + "minus"}});
  }
  Interface waist{count == 2 ? "front_back" : "gores" + std::to_string(count), {}};
  for (const auto& n : names) waist.edges.push_back({n, "top"});
  part.interfaces["waist"] = waist;
  return part;
}

}  // namespace

ComponentKind skirt_kind() {
  ComponentKind k;
  k.name = "skirt";
  k.summary = "a gored skirt of 2, 4 or 8 panels";
  k.params = {"length_cm", "waist_ease_cm", "hip_ease_cm", "hem_ratio"};
  k.optional_params = {{"top_shift_cm", 0}};
  k.options = {{"panels", {"2", "4", "8"}}};
  k.layout = [](const std::string& iface, const std::map<std::string, std::string>& o) {
    if (iface != "waist") return std::string();
    return o.at("panels") == "2" ? std::string("front_back") : "gores" + o.at("panels");
  };
  k.build = build;
  return k;
}

}  // namespace nt::synth
