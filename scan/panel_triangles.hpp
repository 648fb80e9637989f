// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A panel as a flat polygon cut into triangles (PCL's ear clipping), to look at
// a pattern placed in 3D against its input. The simulator's meshing of panels
// for draping is synth/panel_mesh.hpp.

#include "garment/pattern.hpp"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace nt {

struct PanelPolygon {
  std::vector<Eigen::Vector2d> outline;       // panel frame, cm: a straight edge is one segment, a curve eight
  std::vector<std::array<int, 3>> triangles;  // indices into outline
};

PanelPolygon triangulate_panel(const Panel& panel);

}  // namespace nt
