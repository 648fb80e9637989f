// SPDX-License-Identifier: BSD-3-Clause
#include "garment/chart.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace nt {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else if (ch == '&')
      out += "&amp;";
    else
      out += ch;
  }
  return out;
}

bool drawn(const std::pair<double, double>& p, bool log_y) {
  return std::isfinite(p.first) && std::isfinite(p.second) && (!log_y || p.second > 0);
}

// The y axis: linear from 0, or log10 over whole decades.
struct Axis {
  double lo = 0, hi = 1;  // in log10 units for a log axis
  bool log = false;
  double value(double y) const { return log ? std::log10(y) : y; }
};

Axis y_axis(const Chart& c) {
  double lo = 1e300, hi = -1e300;
  for (const auto& s : c.series)
    for (const auto& p : s.points)
      if (drawn(p, c.log_y)) lo = std::min(lo, p.second), hi = std::max(hi, p.second);
  Axis a;
  a.log = c.log_y;
  if (!a.log) {
    a.hi = c.y_max > 0 ? c.y_max : std::max(1.0, hi > -1e300 ? std::ceil(hi * 1.1) : 1.0);
    return a;
  }
  if (!(lo <= hi)) lo = 1e-3, hi = 1e-2;
  if (!(lo < hi)) lo /= 2, hi = lo * 10;
  a.lo = std::floor(std::log10(lo));
  a.hi = std::max(a.lo + 1, std::ceil(std::log10(hi)));
  return a;
}

void draw(std::ostringstream& s, const Chart& c, double ox, double width, double height) {
  const double left = 65, right = 15, top = 40, bottom = 48;
  double x_max = c.x_max;
  if (x_max <= 0)
    for (const auto& series : c.series)
      for (const auto& p : series.points)
        if (drawn(p, c.log_y)) x_max = std::max(x_max, p.first);
  x_max = std::max(x_max, 1e-9);
  const Axis axis = y_axis(c);
  auto x = [&](double v) { return ox + left + (width - left - right) * v / x_max; };
  auto y = [&](double v) { return top + (height - top - bottom) * (axis.hi - axis.value(v)) / (axis.hi - axis.lo); };
  s << "<text x=\"" << ox + width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << escaped(c.title)
    << "</text>\n";
  const int lines = axis.log ? int(axis.hi - axis.lo) : 4;
  for (int t = 0; t <= lines; ++t) {
    const double at = axis.log ? std::pow(10, axis.lo + t) : axis.hi * t / lines;
    std::ostringstream label;
    if (axis.log)
      label << "1e" << int(axis.lo + t);
    else
      label << at;
    s << "<line x1=\"" << x(0) << "\" x2=\"" << x(x_max) << "\" y1=\"" << y(at) << "\" y2=\"" << y(at)
      << "\" stroke=\"#ddd\"/><text x=\"" << x(0) - 6 << "\" y=\"" << y(at) + 4 << "\" text-anchor=\"end\">"
      << label.str() << "</text>\n";
  }
  s << "<line x1=\"" << x(0) << "\" y1=\"" << height - bottom << "\" x2=\"" << x(x_max) << "\" y2=\"" << height - bottom
    << "\" stroke=\"black\"/>\n";
  for (double v : c.x_ticks)
    s << "<text x=\"" << x(v) << "\" y=\"" << height - bottom + 16 << "\" text-anchor=\"middle\" font-size=\"10\">" << v
      << "</text>\n";
  s << "<text x=\"" << (x(0) + x(x_max)) / 2 << "\" y=\"" << height - 10 << "\" text-anchor=\"middle\">"
    << escaped(c.x_label) << "</text>\n";
  for (size_t k = 0; k < c.series.size(); ++k) {
    const ChartSeries& series = c.series[k];
    s << "<polyline fill=\"none\" stroke=\"" << series.colour << "\" stroke-width=\"2\" points=\"";
    for (const auto& p : series.points)
      if (drawn(p, c.log_y)) s << x(p.first) << "," << y(p.second) << " ";
    s << "\"/>\n<text x=\"" << ox + width - right - 80 << "\" y=\"" << top + 15 + 16 * double(k) << "\" fill=\""
      << series.colour << "\">" << escaped(series.name) << "</text>\n";
  }
}

}  // namespace

std::string charts_svg(const std::vector<Chart>& charts, double width, double height) {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width * double(std::max<size_t>(1, charts.size()))
    << "\" height=\"" << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (size_t i = 0; i < charts.size(); ++i) draw(s, charts[i], width * double(i), width, height);
  s << "</svg>\n";
  return s.str();
}

}  // namespace nt
