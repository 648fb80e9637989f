// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A pattern as DXF-AAMA, the exchange format of pattern CAD (ASTM D6673
// layer conventions), written with dxflib: DXF R12, millimetres, one block
// per panel inserted side by side, holding
//   layer 1   the boundary (the cut line) as a closed POLYLINE, and the piece
//             text "Piece Name: NAME", "Quantity: 1"
//   layer 2   turn points (POINT) of the boundary and the sew line
//   layer 3   curve points (POINT), likewise
//   layer 4   notches: a LINE from the boundary inward, the notch depth long
//   layer 7   the grain line (LINE, along the panel's y axis)
//   layer 14  the sew line, when there is a seam allowance
// and, in the entities, the style text ("Style Name: ...", "Units: METRIC").
// Curves are polylines within the chord tolerance of the options.
//
//   nt::write_dxf_aama(pattern, nt::CuttingOptions{}, out_dir / "pattern.dxf");

#include "garment/cutting.hpp"
#include "garment/pattern.hpp"

#include <filesystem>

namespace nt {

// Atomic, like write_file_atomic: the file is complete or left as it was.
// Throws nt::FileError naming the file when it cannot be written, and
// std::invalid_argument as nt::cutting_pieces does.
void write_dxf_aama(const Pattern& pattern, const CuttingOptions& options, const std::filesystem::path& file);

// DXF block names allow letters, digits, '_', '-' and '$': the panel name with
// every other character made '_' (write_dxf_aama adds "_2", "_3" where two
// panels' names would still meet).
std::string dxf_block_name(const std::string& panel_name);

}  // namespace nt
