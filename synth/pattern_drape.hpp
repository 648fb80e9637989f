// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Draping a sewing pattern: its panels meshed (panel_mesh.hpp), placed where
// the pattern puts them and sewn on the body by the cloth simulator
// (drape.hpp). What `synth` does to every generated design, and what checks
// that a predicted pattern can be sewn again.
//
//   nt::synth::PatternDrape d = nt::synth::drape_pattern(pattern, body.field, {}, {});
//   if (!d.result.passed) std::cerr << d.result.failure << "\n";
//
// When a pattern does not sew, the widest open seam is named in the failure;
// it is not always the one at fault: a wrong stitch (a hem sewn to a waist)
// may close and pull the right seams beside it open. (Leaving out the widest
// open stitch and draping again was tried as a repair: it dropped right
// stitches first.)

#include "garment/pattern.hpp"
#include "synth/collision.hpp"
#include "synth/drape.hpp"
#include "synth/panel_mesh.hpp"

namespace nt::synth {

struct PatternDrape {
  GarmentMesh garment;  // the panel meshes as placed, before draping
  Triangles faces;      // of the cloth, = garment.triangles
  DrapeResult result;   // positions: the draped vertices of `garment`
};

// Throws PatternError (a panel that cannot be meshed) or std::invalid_argument.
PatternDrape drape_pattern(const Pattern& pattern, const DistanceField& body, const DrapeSettings& settings,
                           const PanelMeshOptions& mesh_options);

}  // namespace nt::synth
