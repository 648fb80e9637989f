// SPDX-License-Identifier: BSD-3-Clause
#include "synth/pattern_drape.hpp"

namespace nt::synth {

PatternDrape drape_pattern(const Pattern& pattern, const DistanceField& body, const DrapeSettings& settings,
                           const PanelMeshOptions& mesh_options) {
  PatternDrape out;
  out.garment = mesh_pattern(pattern, mesh_options);
  const ClothMesh cloth = cloth_mesh(out.garment);
  out.faces = cloth.faces;
  out.result = drape(cloth, body, settings);
  return out;
}

}  // namespace nt::synth
