// SPDX-License-Identifier: BSD-3-Clause
// The waistband: a front and a back band (wb_front, wb_back) sewn at the
// sides. Its top is free or sewn to a bodice; its bottom holds a skirt
// (front_back) or pants (quarters). Drawn in front view, x = world X, y = height.
#include <cmath>

#include "garment/geometry.hpp"
#include "synth/component.hpp"

namespace nt::synth {
namespace {

Outline band_outline(double length, double top_y, double width, bool quarters) {
  const double half = length / 2, bottom_y = top_y - width;
  Outline o({-half, bottom_y});
  if (quarters)
    o.line_to({0, bottom_y}, "bottom_right").line_to({half, bottom_y}, "bottom_left");
  else
    o.line_to({half, bottom_y}, "bottom");
  o.line_to({half, top_y}, "side_left").line_to({-half, top_y}, "top").close_line("side_right");
  return o;
}

Part build(const ComponentInput& in) {
  const Landmarks& lm = in.landmarks;
  const bool quarters = in.option("bottom_seam") == "quarters";
  double front_cm = (girth(lm.waist_width, lm.waist_depth) + in.param("ease_cm")) / 2, back_cm = front_cm;
  double top_y = lm.waist_height + in.param_or("top_shift_cm", 0) + in.param("width_cm") / 2;
  if (const Seam* top = in.seam("top")) {
    front_cm = top->lengths_cm.at(0);
    back_cm = top->lengths_cm.at(1);
    top_y = top->height_cm;
  }
  const double width = in.param("width_cm");
  const double z = lm.waist_depth / 2 + kLayoutGapCm, z_centre = lm.waist_center_z;
  Part part;
  part.panels.push_back(make_panel("wb_front", band_outline(front_cm, top_y, width, quarters)));
  place(part.panels.back(),
        Frame{{0, 0, z_centre + z}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()});
  part.panels.push_back(make_panel("wb_back", band_outline(back_cm, top_y, width, quarters)));
  place(part.panels.back(),
        Frame{{0, 0, z_centre - z}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()});
  for (const std::string side : {"side_left", "side_right"})
    part.stitches.push_back({{"wb_front", side}, {"wb_back", side}});
  part.interfaces["top"] = {"front_back", {{"wb_front", "top"}, {"wb_back", "top"}}};
  if (quarters)
    part.interfaces["bottom"] = {"quarters",
                                 {{"wb_front", "bottom_right"},
                                  {"wb_front", "bottom_left"},
                                  {"wb_back", "bottom_left"},
                                  {"wb_back", "bottom_right"}}};
  else
    part.interfaces["bottom"] = {"front_back", {{"wb_front", "bottom"}, {"wb_back", "bottom"}}};
  return part;
}

}  // namespace

ComponentKind waistband_kind() {
  ComponentKind k;
  k.name = "waistband";
  k.summary = "a band around the waist, front and back; a bodice above, a skirt or pants below";
  k.params = {"width_cm", "ease_cm"};
  k.optional_params = {{"top_shift_cm", 0}};
  k.options = {{"bottom_seam", {"front_back", "quarters"}}};
  k.layout = [](const std::string& iface, const std::map<std::string, std::string>& o) {
    if (iface == "top") return std::string("front_back");
    if (iface == "bottom") return o.at("bottom_seam");
    return std::string();
  };
  k.build = build;
  return k;
}

}  // namespace nt::synth
