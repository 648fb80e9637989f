// SPDX-License-Identifier: BSD-3-Clause
#include "garment/pattern.hpp"

namespace nt {

const Panel* Pattern::find(const std::string& panel_name) const {
  for (const Panel& panel : panels)
    if (panel.name == panel_name) return &panel;
  return nullptr;
}

Panel* Pattern::find(const std::string& panel_name) {
  for (Panel& panel : panels)
    if (panel.name == panel_name) return &panel;
  return nullptr;
}

bool operator==(const Edge& a, const Edge& b) {
  return a.start == b.start && a.end == b.end && a.curved == b.curved && a.curvature == b.curvature;
}

bool operator==(const Panel& a, const Panel& b) {
  return a.name == b.name && a.panel_class == b.panel_class && a.vertices == b.vertices && a.edges == b.edges &&
         a.translation == b.translation && a.rotation_deg == b.rotation_deg && a.extra_json == b.extra_json;
}

bool operator==(const Stitch& a, const Stitch& b) { return a.a == b.a && a.b == b.b; }

bool operator==(const Pattern& a, const Pattern& b) {
  return a.name == b.name && a.panels == b.panels && a.stitches == b.stitches && a.panel_order == b.panel_order &&
         a.extra_json == b.extra_json && a.extra_properties == b.extra_properties && a.extra_pattern == b.extra_pattern;
}

}  // namespace nt
