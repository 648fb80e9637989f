// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A draped pattern as the packet's mesh: the draped vertices, the cloth's
// faces, one panel label per vertex.

#include "pipeline/packet.hpp"
#include "synth/pattern_drape.hpp"

namespace nt {

inline Mesh draped_mesh(const synth::PatternDrape& d) {
  Mesh mesh;
  mesh.vertices = d.result.positions.cast<float>();
  mesh.faces = d.faces;
  mesh.label_names = d.garment.panel_names;
  mesh.labels = d.garment.vertex_panel;
  return mesh;
}

}  // namespace nt
