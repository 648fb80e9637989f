// SPDX-License-Identifier: BSD-3-Clause
// The hood: a left and a right side (hood_left, hood_right) sewn along the
// back of the head, their lower edges sewn to the neckline halves of the
// bodice. Drawn in side view of the left side: u towards the back, v up, the
// side neck point at the origin.
#include <algorithm>
#include <cmath>

#include "garment/geometry.hpp"
#include "synth/component.hpp"

namespace nt::synth {
namespace {

using V2 = Eigen::Vector2d;

Part build(const ComponentInput& in) {
  const Seam* neck = in.seam("neck");
  if (neck == nullptr || neck->lengths_cm.size() != 4)
    throw DesignError("hood '" + in.name + "': needs the 4 neckline halves of a bodice");
  const Landmarks& lm = in.landmarks;
  const double front_cm = neck->lengths_cm[0], back_cm = neck->lengths_cm[1];
  // The lower edges are straight and exactly as long as the neckline halves;
  // their slopes follow the neckline, low in front, nearly level at the back.
  const double front_slope = 30.0 * M_PI / 180, back_slope = 8.0 * M_PI / 180;
  const V2 side(0, 0);
  const V2 front = front_cm * V2(-std::cos(front_slope), -std::sin(front_slope));
  const V2 back = back_cm * V2(std::cos(back_slope), -std::sin(back_slope));
  const double height = in.param("height_cm");
  const double depth = std::max(in.param("depth_cm"), back.x() - front.x() + 6);
  // The crown (top of the face opening) sits near the front; the back seam rounds
  // the back of the head towards a control point beyond the hood's depth (a
  // quadratic reaches about half way to its control point).
  const V2 crown(front.x() + 0.2 * depth, height);

  Outline o(front);
  o.line_to(side, "neck_front").line_to(back, "neck_back");
  o.curve_to(crown, {front.x() + 1.5 * depth, in.param("back_bulge") * height}, "back_seam");
  o.close_curve(0.5 * (crown + front) - V2(in.param("opening_bulge_cm"), 0), "opening");
  NamedPanel left = make_panel("hood_left", o);

  const double x = std::max(lm.head_width / 2, 6.0) + 2.0;
  place(left, Frame{{x, lm.neck_base.y() + 3.0, lm.neck_base.z()},
                    -Eigen::Vector3d::UnitZ(),
                    Eigen::Vector3d::UnitY(),
                    Eigen::Vector3d::UnitX()});
  NamedPanel right = mirrored_left_right(left, "hood_right");

  Part part;
  part.panels = {left, right};
  part.stitches.push_back({{"hood_left", "back_seam"}, {"hood_right", "back_seam"}});
  part.interfaces["neck"] = {"neck_halves",
                             {{"hood_left", "neck_front"},
                              {"hood_left", "neck_back"},
                              {"hood_right", "neck_front"},
                              {"hood_right", "neck_back"}}};
  return part;
}

}  // namespace

ComponentKind hood_kind() {
  ComponentKind k;
  k.name = "hood";
  k.summary = "a hood of two sides, sewn to the split neckline of a bodice";
  k.params = {"height_cm", "depth_cm", "back_bulge", "opening_bulge_cm"};
  k.layout = [](const std::string& iface, const std::map<std::string, std::string>&) {
    return iface == "neck" ? std::string("neck_halves") : std::string();
  };
  k.needs_partner = {"neck"};
  k.build = build;
  return k;
}

}  // namespace nt::synth
