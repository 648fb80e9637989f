// SPDX-License-Identifier: BSD-3-Clause
#include "cutting/pdf.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"
#include "garment/geometry.hpp"
#include "garment/sheet_layout.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

namespace nt {
namespace {

constexpr double kPointsPerCm = 72.0 / 2.54;
constexpr double kSheetMarginCm = 2.0;  // around each piece on the sheet
constexpr double kBandCm = 8.0;         // above the pieces: the test square and its words
constexpr double kSquareWidthCm = 10.0, kSquareHeightCm = 5.0;

struct Paper {
  double width_pt, height_pt;
};

Paper paper_of(const PdfOptions& options) {
  if (options.paper == "a4") return {21.0 * kPointsPerCm, 29.7 * kPointsPerCm};
  if (options.paper == "letter") return {8.5 * 72, 11 * 72};
  throw std::invalid_argument("unknown paper \"" + options.paper + "\": a4 or letter");
}

// Printable width and height of a page, and the step from one page's content to the next's, cm.
struct Window {
  double width, height, step_x, step_y;
};

Window window_of(const PdfOptions& options) {
  const Paper paper = paper_of(options);
  Window w;
  w.width = paper.width_pt / kPointsPerCm - 2 * options.margin_cm;
  w.height = paper.height_pt / kPointsPerCm - 2 * options.margin_cm;
  w.step_x = w.width - options.overlap_cm;
  w.step_y = w.height - options.overlap_cm;
  if (!(options.margin_cm >= 0) || !(options.overlap_cm >= 0) || w.step_x < 2 || w.step_y < 2)
    throw std::invalid_argument("the page margins and overlap leave no room to print on");
  return w;
}

int tiles(double length, double window, double step) {
  return length <= window ? 1 : 1 + int(std::ceil((length - window) / step - 1e-9));
}

std::string row_name(int row) {
  std::string name;
  for (int r = row + 1; r > 0; r = (r - 1) / 26) name.insert(name.begin(), char('A' + (r - 1) % 26));
  return name;
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void centred_text(cairo_t* cr, const Eigen::Vector2d& at, const std::string& words, double size_cm) {
  cairo_set_font_size(cr, size_cm);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, words.c_str(), &extents);
  cairo_move_to(cr, at.x() - extents.width / 2 - extents.x_bearing, at.y() - extents.height / 2 - extents.y_bearing);
  cairo_show_text(cr, words.c_str());
}

void path_of(cairo_t* cr, const std::vector<OutlinePoint>& line, const SheetPiece& placed, const Eigen::Vector2d& shift) {
  for (size_t i = 0; i < line.size(); ++i) {
    const Eigen::Vector2d p = placed.to_sheet(line[i].at) + shift;
    i == 0 ? cairo_move_to(cr, p.x(), p.y()) : cairo_line_to(cr, p.x(), p.y());
  }
  cairo_close_path(cr);
}

// Everything on the sheet, in sheet cm (y down); the pieces start kBandCm down.
void draw_sheet(cairo_t* cr, const Pattern& pattern, const SheetLayout& layout,
                const std::vector<CuttingPiece>& pieces, const CuttingOptions& cutting, bool test_square) {
  const Eigen::Vector2d shift(0, kBandCm);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  if (test_square) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, kSheetMarginCm, 1.0, kSquareWidthCm, kSquareHeightCm);
    cairo_fill(cr);
    cairo_move_to(cr, kSheetMarginCm, 1.0 + kSquareHeightCm + 0.8);
    cairo_set_font_size(cr, 0.45);
    cairo_show_text(cr, "Test square: 10 cm x 5 cm when printed at 100 % (no \"fit to page\")");
  }
  const std::map<std::pair<std::string, int>, int> stitch_of_edge = stitch_of_edges(pattern);
  for (const SheetPiece& placed : layout.pieces) {
    const size_t k = size_t(placed.panel - pattern.panels.data());
    const CuttingPiece& piece = pieces[k];
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.04);
    path_of(cr, piece.cut_line, placed, shift);
    cairo_stroke(cr);
    const double dash[] = {0.3, 0.2};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 0.025);
    path_of(cr, piece.sew_line, placed, shift);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_width(cr, 0.04);
    for (const Notch& n : piece.notches) {
      const Eigen::Vector2d a = placed.to_sheet(n.at) + shift;
      const Eigen::Vector2d b = placed.to_sheet(n.at + n.inward * cutting.notch_depth_cm) + shift;
      cairo_move_to(cr, a.x(), a.y());
      cairo_line_to(cr, b.x(), b.y());
    }
    cairo_stroke(cr);
    // Grain line with an arrow at each end.
    const Eigen::Vector2d a = placed.to_sheet(piece.grain_start) + shift, b = placed.to_sheet(piece.grain_end) + shift;
    const Eigen::Vector2d along = (b - a).normalized(), across(-along.y(), along.x());
    cairo_set_line_width(cr, 0.03);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    for (const auto& [tip, sign] : {std::pair{b, 1.0}, std::pair{a, -1.0}}) {
      const Eigen::Vector2d back = tip - sign * along * 1.0, left = back + across * 0.4, right = back - across * 0.4;
      cairo_move_to(cr, left.x(), left.y());
      cairo_line_to(cr, tip.x(), tip.y());
      cairo_line_to(cr, right.x(), right.y());
    }
    cairo_stroke(cr);
    const Panel& panel = *placed.panel;
    const Eigen::Vector2d middle = placed.corner + Eigen::Vector2d(placed.width(), placed.height()) / 2 + shift;
    centred_text(cr, middle + Eigen::Vector2d(0, -1.2), panel.name, std::clamp(placed.width() * 0.08, 0.5, 1.5));
    centred_text(cr, middle + Eigen::Vector2d(0, 0.2), "cut 1", 0.5);
    // Stitch numbers inside each stitched edge's middle: the edges of one number are sewn together.
    for (int e = 0; e < int(panel.edges.size()); ++e) {
      const auto stitch = stitch_of_edge.find({panel.name, e});
      if (stitch == stitch_of_edge.end()) continue;
      centred_text(cr, placed.to_sheet(stitch_label_point(panel, e, 1.2)) + shift, std::to_string(stitch->second + 1),
                   0.5);
    }
  }
}

}  // namespace

PdfTiling pdf_tiling(double width_cm, double height_cm, const PdfOptions& options) {
  const Window w = window_of(options);
  const Paper paper = paper_of(options);
  PdfTiling t;
  t.columns = tiles(width_cm, w.width, w.step_x);
  t.rows = tiles(height_cm, w.height, w.step_y);
  t.page_width_pt = paper.width_pt;
  t.page_height_pt = paper.height_pt;
  return t;
}

PdfTiling write_tiled_pdf(const Pattern& pattern, const CuttingOptions& cutting, const PdfOptions& options,
                     const std::filesystem::path& file) {
  const std::vector<CuttingPiece> pieces = cutting_pieces(pattern, cutting);
  const Window w = window_of(options);
  // Rows as wide as a whole number of pages: of those, the layout that needs the fewest pages.
  SheetLayout layout;
  PdfTiling tiling;
  const double allowance = std::max(cutting.seam_allowance_cm, cutting.hem_allowance_cm);
  for (int pages_wide = 1; pages_wide <= 8; ++pages_wide) {
    SheetLayout candidate = lay_out_sheet(pattern, allowance, kSheetMarginCm, w.width + (pages_wide - 1) * w.step_x);
    const double cw = std::max(candidate.width, kSheetMarginCm + kSquareWidthCm + 1);
    const double ch = candidate.height + kBandCm;
    const PdfTiling t = pdf_tiling(cw, ch, options);
    if (pages_wide == 1 || t.rows * t.columns < tiling.rows * tiling.columns) {
      layout = std::move(candidate);
      tiling = t;
    }
  }
  // A page with nothing of the pattern on it is left out (the overview shows which).
  auto blank = [&](int row, int column) {
    const Eigen::Vector2d low(column * w.step_x, row * w.step_y), high = low + Eigen::Vector2d(w.width, w.height);
    if (row == 0 && column == 0) return false;  // the test square
    for (const SheetPiece& p : layout.pieces) {
      const Eigen::Vector2d a = p.corner + Eigen::Vector2d(0, kBandCm), b = a + Eigen::Vector2d(p.width(), p.height());
      if (a.x() < high.x() && b.x() > low.x() && a.y() < high.y() && b.y() > low.y()) return false;
    }
    return true;
  };

  std::string content;
  cairo_surface_t* surface =
      cairo_pdf_surface_create_for_stream(append, &content, tiling.page_width_pt, tiling.page_height_pt);
  cairo_t* cr = cairo_create(surface);
  const double m = options.margin_cm;
  for (int row = 0; row < tiling.rows; ++row)
    for (int column = 0; column < tiling.columns; ++column) {
      if (blank(row, column)) continue;
      ++tiling.printed;
      cairo_save(cr);
      cairo_scale(cr, kPointsPerCm, kPointsPerCm);
      const Eigen::Vector2d origin(column * w.step_x, row * w.step_y);  // sheet point at the window's corner
      cairo_save(cr);
      cairo_rectangle(cr, m, m, w.width, w.height);
      cairo_clip(cr);
      cairo_translate(cr, m - origin.x(), m - origin.y());
      draw_sheet(cr, pattern, layout, pieces, cutting, true);
      cairo_restore(cr);
      // Assembly: the overlap's border on the right and at the bottom is
      // where the next page's window begins; lay that page's left (top)
      // border on it.
      cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
      cairo_set_line_width(cr, 0.02);
      const double dash[] = {0.15, 0.15};
      cairo_set_dash(cr, dash, 2, 0);
      if (column + 1 < tiling.columns) {
        cairo_move_to(cr, m + w.step_x, m);
        cairo_line_to(cr, m + w.step_x, m + w.height);
      }
      if (row + 1 < tiling.rows) {
        cairo_move_to(cr, m, m + w.step_y);
        cairo_line_to(cr, m + w.width, m + w.step_y);
      }
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_rectangle(cr, m, m, w.width, w.height);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
      const std::string label = row_name(row) + std::to_string(column + 1);
      cairo_set_font_size(cr, std::min(0.6, std::max(m * 0.6, 0.25)));
      cairo_move_to(cr, m, std::max(m * 0.75, 0.4));
      cairo_show_text(cr, (label + "   (row " + row_name(row) + " of " + row_name(tiling.rows - 1) + ", column " +
                           std::to_string(column + 1) + " of " + std::to_string(tiling.columns) + ")")
                              .c_str());
      cairo_restore(cr);
      cairo_show_page(cr);
    }
  // The overview: the whole sheet fitted to one page, with the page grid.
  {
    const double grid_width = (tiling.columns - 1) * w.step_x + w.width;
    const double grid_height = (tiling.rows - 1) * w.step_y + w.height;
    const double scale = std::min(w.width / grid_width, (w.height - 1) / grid_height);
    cairo_save(cr);
    cairo_scale(cr, kPointsPerCm, kPointsPerCm);
    cairo_translate(cr, m, m + 1);
    cairo_scale(cr, scale, scale);
    draw_sheet(cr, pattern, layout, pieces, cutting, true);
    cairo_set_source_rgb(cr, 0.2, 0.3, 0.8);
    cairo_set_line_width(cr, 0.05 / scale);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    for (int row = 0; row < tiling.rows; ++row)
      for (int column = 0; column < tiling.columns; ++column) {
        cairo_rectangle(cr, column * w.step_x, row * w.step_y, w.width, w.height);
        cairo_stroke(cr);
        if (blank(row, column)) continue;
        cairo_set_font_size(cr, 0.5 / scale);
        cairo_move_to(cr, column * w.step_x + 0.3 / scale, row * w.step_y + 0.8 / scale);
        cairo_show_text(cr, (row_name(row) + std::to_string(column + 1)).c_str());
      }
    cairo_restore(cr);
    cairo_save(cr);
    cairo_scale(cr, kPointsPerCm, kPointsPerCm);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 0.45);
    cairo_move_to(cr, m, m + 0.4);
    const int percent = int(std::lround(100 * scale));
    cairo_show_text(cr, ("Overview at " + std::to_string(percent) + " %: " + std::to_string(tiling.printed) +
                         " pages in " + std::to_string(tiling.rows) + " rows of " + std::to_string(tiling.columns) +
                         " (unlabelled ones are blank and not printed)")
                            .c_str());
    cairo_restore(cr);
    cairo_show_page(cr);
  }
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw FileError("cannot write " + file.string() + ": cairo: " + cairo_status_to_string(status));
  write_file_atomic(file, content);
  return tiling;
}

}  // namespace nt
