// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A pattern as a tiled PDF to print at home at 1:1, drawn with cairo: the
// pieces (cut line solid, sew line dashed, notches, grain lines, names, stitch
// numbers) laid out in rows a whole number of pages wide (the number that
// needs the fewest pages) and cut into pages of A4 or Letter that overlap by
// a margin; pages the pattern does not reach are left out. Each page has its label (row letter, column number:
// "B3") and assembly marks (the overlap's border, where the next page's
// content starts); the first page holds a 10 cm x 5 cm test square to check
// the printer's scale. A last page shows the whole layout at reduced scale
// with the page grid.
//
//   nt::write_tiled_pdf(pattern, nt::CuttingOptions{}, nt::PdfOptions{}, out_dir / "pattern.pdf");

#include "garment/cutting.hpp"
#include "garment/pattern.hpp"

#include <filesystem>
#include <string>

namespace nt {

struct PdfOptions {
  std::string paper = "a4";   // "a4" (21 x 29.7 cm) or "letter" (8.5 x 11 in)
  double margin_cm = 1.0;     // unprinted border of each page
  double overlap_cm = 1.5;    // content repeated on neighbouring pages, to glue them
};

// The tiles a layout of `width_cm` x `height_cm` needs on the paper.
struct PdfTiling {
  int columns = 0, rows = 0;
  int printed = 0;  // pages written, the overview not counted: blank tiles are left out
  double page_width_pt = 0, page_height_pt = 0;
};
PdfTiling pdf_tiling(double width_cm, double height_cm, const PdfOptions& options);

// Atomic, like write_file_atomic; returns the tiling of its pages (the overview
// page follows them). Throws std::invalid_argument for an unknown paper or
// margins that leave no room, nt::FileError when the file cannot be written.
PdfTiling write_tiled_pdf(const Pattern& pattern, const CuttingOptions& cutting, const PdfOptions& options,
                     const std::filesystem::path& file);

}  // namespace nt
