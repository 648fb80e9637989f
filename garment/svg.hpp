// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A drawing of a sewing pattern for people: the panels laid out flat side by
// side (upright, not overlapping), curves as SVG quadratic Beziers, panel names,
// and each stitch drawn in its own colour on both of its edges with the
// stitch's number at each edge's middle; free edges are black. Coordinates are
// centimetres (the viewBox is in cm, the page size says cm) and a 10 cm scale
// bar is included.
//
// Markup that tools (and tests) can rely on:
//   <g class="panel" data-name="NAME" transform="translate(X Y)"> per panel,
//   holding one <path class="edge" data-panel=.. data-edge=.. stroke=..> per edge
//   ("M x y L x y", or "M x y Q cx cy x y" when curved; stitched edges also
//   have class "stitched" and data-stitch="K"), in coordinates local to the group.
//
//   nt::write_svg(pattern, out_dir / "pattern.svg");

#include "garment/cutting.hpp"
#include "garment/pattern.hpp"

#include <filesystem>
#include <string>

namespace nt {

// Edges must refer to existing vertices (std::out_of_range otherwise); loops
// need not be closed, so broken predictions can be looked at too. With
// `cutting`, each closed panel also gets its cut line (<path class="cut-line">,
// the seam allowance outside the edges), its notches (<path class="notch">)
// and grain line (<path class="grain-line">), as nt::cutting_pieces gives them.
std::string draw_svg(const Pattern& pattern, const CuttingOptions* cutting = nullptr);

// Atomic, like write_file_atomic.
void write_svg(const Pattern& pattern, const std::filesystem::path& file, const CuttingOptions* cutting = nullptr);

}  // namespace nt
