// SPDX-License-Identifier: BSD-3-Clause
#include "garment/chart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

namespace nt {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The points of the k-th polyline, as "x,y" pairs.
std::vector<std::pair<double, double>> polyline(const std::string& svg, int k) {
  const std::regex line("<polyline[^>]*points=\"([^\"]*)\"");
  auto it = std::sregex_iterator(svg.begin(), svg.end(), line);
  for (int i = 0; i < k; ++i) ++it;
  std::vector<std::pair<double, double>> out;
  std::istringstream in((*it)[1].str());
  std::string pair;
  while (in >> pair)
    out.push_back({std::stod(pair.substr(0, pair.find(','))), std::stod(pair.substr(pair.find(',') + 1))});
  return out;
}

TEST(Chart, LinearAxesPutTheDataWhereItBelongs) {
  Chart c;
  c.title = "A & B";
  c.x_label = "sigma";
  c.x_ticks = {0, 1, 2};
  c.y_max = 100;
  c.series.push_back({"seen", "#000", {{0, 0}, {1, 50}, {2, 100}, {3, NAN}}});
  c.series.push_back({"unseen", "#111", {{0, 100}}});
  const std::string svg = charts_svg({c, c}, 400, 300);
  EXPECT_NE(svg.find("width=\"800\" height=\"300\""), std::string::npos);  // two charts side by side
  EXPECT_EQ(count(svg, "<polyline"), 4);
  EXPECT_NE(svg.find("A &amp; B"), std::string::npos);
  const auto p = polyline(svg, 0);
  ASSERT_EQ(p.size(), 3u);  // the NaN is left out
  // Evenly spaced along x, from the bottom of the plot to its top along y.
  EXPECT_NEAR(p[1].first - p[0].first, p[2].first - p[1].first, 1e-9);
  EXPECT_NEAR(p[0].second - p[1].second, p[1].second - p[2].second, 1e-9);
  EXPECT_GT(p[0].second, p[2].second);
  EXPECT_NEAR(polyline(svg, 1)[0].second, p[2].second, 1e-9);      // 100 is 100 in both series
  EXPECT_NEAR(polyline(svg, 2)[0].first, p[0].first + 400, 1e-9);  // the second chart, shifted by its width
  EXPECT_NE(svg.find(">100</text>"), std::string::npos);
  EXPECT_NE(svg.find(">50</text>"), std::string::npos);
}

TEST(Chart, LogAxisHasWholeDecadesAndSkipsWhatItCannotShow) {
  Chart c;
  c.log_y = true;
  c.series.push_back({"loss", "#000", {{1, 0.02}, {2, 0.5}, {3, 0}, {4, -1}}});
  const std::string svg = charts_svg({c}, 640, 400);
  EXPECT_NE(svg.find(">1e-2</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">1e-1</text>"), std::string::npos);
  EXPECT_NE(svg.find(">1e0</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">1e-3</text>"), std::string::npos);
  const auto p = polyline(svg, 0);
  ASSERT_EQ(p.size(), 2u);
  // 0.02 to 0.5 is log10(25) = 1.4 of the two decades shown.
  const double per_decade = (p[0].second - p[1].second) / std::log10(25.0);
  EXPECT_GT(per_decade, 100);
  EXPECT_LT(per_decade, 200);
}

}  // namespace
}  // namespace nt
