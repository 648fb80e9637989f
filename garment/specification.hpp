// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading and writing the dataset's `specification.json` (format: FACTS.md).
//
//   nt::Pattern pattern = nt::read_specification(sample_dir / "specification.json");
//   nt::write_specification(pattern, out_dir / "specification.json");
//
// Reading checks the structure (with the JSON location of any problem), then
// validate()s the pattern, then brings it to the model's conventions: lengths
// in cm (from any `units_in_meter`), relative curvature (from "absolute"
// control points), and normalized edge loops unless the file declares
// `normalized_edge_loops: true` (stitch edge indices follow the re-ordering).
// Panels come in `panel_order` when the file has one, else in file order.
// Keys the model does not interpret are kept (top level, `properties`,
// `pattern`, and per panel) and written back, so read -> write -> read is exact.
// Edges and stitch sides have fixed keys; any other key there is an error.
// A panel's class is kept under its key "panel_class" when not empty.
//
// Writing always uses relative curvature and cm (`units_in_meter: 100`), and
// declares `normalized_edge_loops` true only if every loop already follows the
// convention (edge_loop_is_normalized), so a reader never trusts a false claim.

#include "garment/edge_loops.hpp"
#include "garment/pattern.hpp"

#include <filesystem>
#include <string>

namespace nt {

// Errors are nt::PatternError naming the file, e.g.
// "spec.json: pattern.panels.front.edges[3].endpoints: vertex 7 does not exist (panel has 5 vertices)".
// A file that cannot be read is an nt::FileError. The pattern's name is the
// sample's: the folder name for ".../<sample>/specification.json", else the file
// name without extension and without a "_specification" suffix.
Pattern read_specification(const std::filesystem::path& file);

// `source_name` only labels error messages; the pattern's name is left empty.
Pattern parse_specification(const std::string& json_text, const std::string& source_name);

std::string format_specification(const Pattern& pattern);

// Both validate() the pattern first (nt::PatternError naming the pattern).
// Writing is atomic: a reader sees the old file or the complete new one.
void write_specification(const Pattern& pattern, const std::filesystem::path& file);

}  // namespace nt
