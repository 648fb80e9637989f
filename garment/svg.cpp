// SPDX-License-Identifier: BSD-3-Clause
#include "garment/svg.hpp"

#include "garment/atomic_file.hpp"
#include "garment/cutting.hpp"
#include "garment/geometry.hpp"
#include "garment/sheet_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace nt {
namespace {

constexpr double kMarginCm = 3.0;     // free space around each panel's box
constexpr double kScaleBandCm = 8.0;  // strip at the bottom holding the scale bar
constexpr double kScaleBarCm = 10.0;
constexpr double kLabelInsetCm = 1.2;  // stitch numbers sit this far inside the edge

std::string number(double v) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3f", v);
  std::string s = text;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string point(const Eigen::Vector2d& p) { return number(p.x()) + " " + number(p.y()); }

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Well-separated colours first; beyond them, hues spaced by the golden angle.
std::string stitch_colour(int stitch) {
  static const char* const palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                        "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#0a5f38"};
  constexpr int kPalette = sizeof palette / sizeof palette[0];
  if (stitch < kPalette) return palette[stitch];
  const double hue = std::fmod(stitch * 137.50776, 360.0) / 60.0;  // HSL with S = 0.7, L = 0.42
  const double chroma = (1 - std::abs(2 * 0.42 - 1)) * 0.7;
  const double x = chroma * (1 - std::abs(std::fmod(hue, 2.0) - 1));
  double rgb[3] = {0, 0, 0};
  const int sector = static_cast<int>(hue) % 6;
  const int order[6][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {0, 2, 1}};
  rgb[order[sector][0]] = chroma;
  rgb[order[sector][1]] = x;
  const double m = 0.42 - chroma / 2;
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround((rgb[0] + m) * 255)),
                static_cast<int>(std::lround((rgb[1] + m) * 255)), static_cast<int>(std::lround((rgb[2] + m) * 255)));
  return text;
}

void draw_panel(const SheetPiece& placed, const std::map<std::pair<std::string, int>, int>& stitch_of_edge,
                const CuttingPiece* piece, double notch_depth, std::string& svg) {
  const Panel& panel = *placed.panel;
  // Panel space has y up, the page y down: flip inside the box.
  auto local = [&](const Eigen::Vector2d& p) { return placed.to_box(p); };

  svg += "  <g class=\"panel\" data-name=\"" + escaped(panel.name) + "\" transform=\"translate(" +
         point(placed.corner) + ")\">\n";
  std::string outline;
  for (int e = 0; e < static_cast<int>(panel.edges.size()); ++e) {
    const int samples = panel.edges[e].curved ? 16 : 2;
    const std::vector<Eigen::Vector2d> points = sample_edge(panel, e, samples);
    for (int i = 0; i + 1 < samples; ++i) outline += (outline.empty() ? "" : " ") + point(local(points[i]));
  }
  if (!outline.empty()) svg += "    <polygon class=\"panel-fill\" points=\"" + outline + "\"/>\n";

  std::string labels;
  for (int e = 0; e < static_cast<int>(panel.edges.size()); ++e) {
    const Edge& edge = panel.edges[e];
    const Eigen::Vector2d s = panel.vertices[edge.start], t = panel.vertices[edge.end];
    std::string d = "M " + point(local(s));
    d += edge.curved ? " Q " + point(local(control_point(panel, e))) + " " + point(local(t)) : " L " + point(local(t));
    const auto stitch = stitch_of_edge.find({panel.name, e});
    const std::string colour = stitch == stitch_of_edge.end() ? "#000000" : stitch_colour(stitch->second);
    svg += "    <path class=\"edge" + std::string(stitch == stitch_of_edge.end() ? "" : " stitched") +
           "\" data-panel=\"" + escaped(panel.name) + "\" data-edge=\"" + std::to_string(e) + "\"";
    if (stitch != stitch_of_edge.end()) svg += " data-stitch=\"" + std::to_string(stitch->second) + "\"";
    svg += " stroke=\"" + colour + "\" d=\"" + d + "\"/>\n";
    if (stitch == stitch_of_edge.end()) continue;
    const Eigen::Vector2d at = local(stitch_label_point(panel, e, kLabelInsetCm));
    labels += "    <text class=\"stitch-label\" x=\"" + number(at.x()) + "\" y=\"" + number(at.y()) + "\" fill=\"" +
              colour + "\">" + std::to_string(stitch->second + 1) + "</text>\n";
  }
  svg += labels;
  if (piece) {
    std::string cut;
    for (const OutlinePoint& p : piece->cut_line) cut += (cut.empty() ? "M " : " L ") + point(local(p.at));
    svg += "    <path class=\"cut-line\" d=\"" + cut + " Z\"/>\n";
    for (const Notch& n : piece->notches)
      svg += "    <path class=\"notch\" d=\"M " + point(local(n.at)) + " L " +
             point(local(n.at + n.inward * notch_depth)) + "\"/>\n";
    // An arrow at each end: the grain may be laid either way along the fabric.
    const Eigen::Vector2d a = local(piece->grain_start), b = local(piece->grain_end);
    const Eigen::Vector2d along = (b - a).norm() > 0 ? Eigen::Vector2d((b - a).normalized()) : Eigen::Vector2d(0, 1);
    const Eigen::Vector2d across(-along.y(), along.x());
    auto head = [&](const Eigen::Vector2d& tip, double sign) {
      const Eigen::Vector2d back = tip - sign * along * 1.2;
      return " M " + point(back + across * 0.6) + " L " + point(tip) + " L " + point(back - across * 0.6);
    };
    svg += "    <path class=\"grain-line\" d=\"M " + point(a) + " L " + point(b) + head(b, 1) + head(a, -1) +
           "\"/>\n";
  }
  const double name_size = std::clamp(std::min(placed.width(), placed.height()) * 0.15, 1.2, 4.0);
  svg += "    <text class=\"panel-name\" x=\"" + number(placed.width() / 2) + "\" y=\"" + number(placed.height() / 2) +
         "\" font-size=\"" + number(name_size) + "\">" + escaped(panel.name) + "</text>\n";
  svg += "  </g>\n";
}

}  // namespace

std::string draw_svg(const Pattern& pattern, const CuttingOptions* cutting) {
  const std::map<std::pair<std::string, int>, int> stitch_of_edge = stitch_of_edges(pattern);
  // A prediction whose loops do not close has no cut line: it is drawn without.
  std::vector<CuttingPiece> pieces;
  if (cutting) {
    try {
      pieces = cutting_pieces(pattern, *cutting);
    } catch (const std::invalid_argument&) {
      pieces.clear();
    }
  }
  const double allowance =
      pieces.empty() ? 0.0 : std::max(cutting->seam_allowance_cm, cutting->hem_allowance_cm);
  SheetLayout layout = lay_out_sheet(pattern, allowance, kMarginCm);
  layout.width = std::max(layout.width, kScaleBarCm + 4 * kMarginCm);
  layout.height += kScaleBandCm;
  const std::string w = number(layout.width), h = number(layout.height);

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "cm\" height=\"" + h + "cm\" viewBox=\"0 0 " + w +
         " " + h + "\">\n";
  if (!pattern.name.empty()) svg += "  <title>" + escaped(pattern.name) + "</title>\n";
  svg +=
      "  <style>\n"
      "    .edge { fill: none; stroke-width: 0.25; stroke-linecap: round; }\n"
      "    .stitched { stroke-width: 0.45; }\n"
      "    .panel-fill { fill: #eef1f5; stroke: none; }\n"
      "    text { font-family: sans-serif; text-anchor: middle; dominant-baseline: middle; }\n"
      "    .stitch-label { font-size: 1.4px; font-weight: bold; }\n"
      "    .cut-line { fill: none; stroke: #000000; stroke-width: 0.12; }\n"
      "    .notch { fill: none; stroke: #000000; stroke-width: 0.2; }\n"
      "    .grain-line { fill: none; stroke: #555555; stroke-width: 0.15; }\n"
      "  </style>\n";
  svg += "  <rect class=\"background\" width=\"" + w + "\" height=\"" + h + "\" fill=\"#ffffff\"/>\n";
  for (const SheetPiece& placed : layout.pieces) {
    const CuttingPiece* piece = nullptr;
    if (!pieces.empty()) piece = &pieces[size_t(placed.panel - pattern.panels.data())];
    draw_panel(placed, stitch_of_edge, piece, cutting ? cutting->notch_depth_cm : 0.0, svg);
  }

  const double bar_y = layout.height - kScaleBandCm / 2, bar_x = kMarginCm;
  svg += "  <g class=\"scale-bar\">\n";
  svg += "    <path d=\"M " + point({bar_x, bar_y}) + " L " + point({bar_x + kScaleBarCm, bar_y}) + " M " +
         point({bar_x, bar_y - 0.5}) + " L " + point({bar_x, bar_y + 0.5}) + " M " +
         point({bar_x + kScaleBarCm, bar_y - 0.5}) + " L " + point({bar_x + kScaleBarCm, bar_y + 0.5}) +
         "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.2\"/>\n";
  svg += "    <text x=\"" + number(bar_x + kScaleBarCm / 2) + "\" y=\"" + number(bar_y + 1.5) +
         "\" font-size=\"1.4\">10 cm</text>\n";
  svg += "  </g>\n</svg>\n";
  return svg;
}

void write_svg(const Pattern& pattern, const std::filesystem::path& file, const CuttingOptions* cutting) {
  write_file_atomic(file, draw_svg(pattern, cutting));
}

}  // namespace nt
