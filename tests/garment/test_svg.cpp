// SPDX-License-Identifier: BSD-3-Clause
#include "garment/svg.hpp"

#include "garment/specification.hpp"
#include "test_support.hpp"

#include <map>
#include <regex>
#include <set>

namespace nt {
namespace {

struct DrawnPanel {
  std::string name;
  Eigen::Vector2d low, high;  // page coordinates of everything the panel's paths reach
};

std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> out;
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod(it->str()));
  return out;
}

// Reads back the panel groups: their translate() and the points of their edge paths.
std::vector<DrawnPanel> drawn_panels(const std::string& svg) {
  std::vector<DrawnPanel> panels;
  static const std::regex group(
      R"re(<g class="panel" data-name="([^"]*)" transform="translate\((-?[0-9.]+) (-?[0-9.]+)\)">([\s\S]*?)</g>)re");
  static const std::regex path(R"re(<path class="edge[^"]*"[^>]* d="([^"]*)")re");
  for (auto g = std::sregex_iterator(svg.begin(), svg.end(), group); g != std::sregex_iterator(); ++g) {
    const Eigen::Vector2d offset(std::stod((*g)[2]), std::stod((*g)[3]));
    DrawnPanel panel{(*g)[1], Eigen::Vector2d::Constant(1e300), Eigen::Vector2d::Constant(-1e300)};
    const std::string body = (*g)[4];
    for (auto p = std::sregex_iterator(body.begin(), body.end(), path); p != std::sregex_iterator(); ++p) {
      const std::vector<double> values = numbers_in((*p)[1]);
      for (std::size_t i = 0; i + 1 < values.size(); i += 2) {
        const Eigen::Vector2d point = offset + Eigen::Vector2d(values[i], values[i + 1]);
        panel.low = panel.low.cwiseMin(point);
        panel.high = panel.high.cwiseMax(point);
      }
    }
    panels.push_back(panel);
  }
  return panels;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string stroke_of(const std::string& svg, const std::string& panel, int edge) {
  const std::regex path("<path class=\"edge[^\"]*\" data-panel=\"" + panel + "\" data-edge=\"" + std::to_string(edge) +
                        "\"[^>]* stroke=\"(#[0-9a-f]{6})\"");
  std::smatch match;
  if (!std::regex_search(svg, match, path)) return "none";
  return match[1];
}

TEST(Svg, DrawsTheSkirt) {
  const Pattern skirt = read_specification(test::spec_file("skirt_2_panels.json"));
  const std::string svg = draw_svg(skirt);

  EXPECT_EQ(count(svg, " Q "), 4u);  // two curved edges per panel
  EXPECT_EQ(count(svg, "<path class=\"edge"), 8u);
  EXPECT_NE(svg.find(">front</text>"), std::string::npos);
  EXPECT_NE(svg.find(">back</text>"), std::string::npos);
  EXPECT_NE(svg.find(">10 cm</text>"), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 "), std::string::npos);

  // Stitch 0 joins front 1 and back 3, stitch 1 front 3 and back 1.
  EXPECT_EQ(stroke_of(svg, "front", 1), stroke_of(svg, "back", 3));
  EXPECT_EQ(stroke_of(svg, "front", 3), stroke_of(svg, "back", 1));
  EXPECT_NE(stroke_of(svg, "front", 1), stroke_of(svg, "front", 3));
  EXPECT_NE(stroke_of(svg, "front", 1), "#000000");
  EXPECT_EQ(stroke_of(svg, "front", 0), "#000000");  // free edges black
  EXPECT_EQ(stroke_of(svg, "back", 2), "#000000");
  EXPECT_EQ(count(svg, "class=\"stitch-label\""), 4u);
  EXPECT_EQ(count(svg, ">1</text>"), 2u);
  EXPECT_EQ(count(svg, ">2</text>"), 2u);
}

// The cut line lies the allowance outside the edges, in the panel's group;
// notches and a grain line per panel; neighbours keep clear of the cut lines.
TEST(Svg, DrawsTheCutLineNotchesAndGrainLineWhenAsked) {
  Pattern pattern;
  pattern.panels = {test::rectangle("a", 20, 30), test::rectangle("b", 20, 30)};
  pattern.stitches = {{{"a", 1}, {"b", 3}}};
  CuttingOptions options;
  options.seam_allowance_cm = 1.5;
  options.hem_allowance_cm = 4;
  const std::string svg = draw_svg(pattern, &options);
  EXPECT_EQ(count(svg, "class=\"cut-line\""), 2u);
  EXPECT_EQ(count(svg, "class=\"notch\""), 6u);  // a 30 cm seam: both ends and the middle, on both sides
  EXPECT_EQ(count(svg, "class=\"grain-line\""), 2u);
  static const std::regex group(
      R"re(<g class="panel" data-name="a" transform="translate\((-?[0-9.]+) (-?[0-9.]+)\)">([\s\S]*?)</g>)re");
  std::smatch g;
  ASSERT_TRUE(std::regex_search(svg, g, group));
  const std::string body = g[3];
  std::smatch edge, cut;
  ASSERT_TRUE(std::regex_search(body, edge, std::regex(R"re(data-edge="0"[^>]* d="M ([-0-9.]+) ([-0-9.]+))re")));
  ASSERT_TRUE(std::regex_search(body, cut, std::regex(R"re(class="cut-line" d="([^"]*)")re")));
  const std::vector<double> c = numbers_in(cut[1]);
  ASSERT_EQ(c.size(), 8u);
  double low_x = 1e9, high_x = -1e9, low_y = 1e9, high_y = -1e9;
  for (size_t i = 0; i < c.size(); i += 2) {
    low_x = std::min(low_x, c[i]), high_x = std::max(high_x, c[i]);
    low_y = std::min(low_y, c[i + 1]), high_y = std::max(high_y, c[i + 1]);
  }
  // Edge 0 starts at the panel's low-left corner (page y grows down): hems 4 cm, the seam (x = 20) 1.5 cm.
  const double x0 = std::stod(edge[1]), y0 = std::stod(edge[2]);
  EXPECT_NEAR(low_x, x0 - 4, 1e-3);
  EXPECT_NEAR(high_x, x0 + 20 + 1.5, 1e-3);
  EXPECT_NEAR(high_y, y0 + 4, 1e-3);
  EXPECT_NEAR(low_y, y0 - 30 - 4, 1e-3);
  EXPECT_GE(std::stod(g[1]) + low_x, 0);  // inside the page
  EXPECT_GE(std::stod(g[2]) + low_y, 0);
  // Without options, or for a loop that does not close, none of it.
  EXPECT_EQ(count(draw_svg(pattern), "cut-line"), 1u);  // the style sheet's rule only
  pattern.panels[1].edges[2].end = 0;
  EXPECT_EQ(count(draw_svg(pattern, &options), "class=\"cut-line\""), 0u);
}

TEST(Svg, PanelsAreUprightAndDoNotOverlap) {
  Pattern pattern;
  const double sizes[][2] = {{60, 70}, {60, 70}, {25, 50}, {25, 50}, {80, 6}, {12, 12}, {40, 30}};
  for (int i = 0; i < 7; ++i)
    pattern.panels.push_back(test::rectangle("p" + std::to_string(i), sizes[i][0], sizes[i][1]));
  pattern.panels[2].edges[2].curved = true;  // top edge bulging up to 8 cm above the box
  pattern.panels[2].edges[2].curvature = {0.5, -16.0 / 25.0};
  pattern.panels[2].translation = {500, 500, 500};  // placement must not matter
  const std::string svg = draw_svg(pattern);

  const std::vector<DrawnPanel> panels = drawn_panels(svg);
  ASSERT_EQ(panels.size(), 7u);
  std::map<std::string, DrawnPanel> by_name;
  for (const DrawnPanel& p : panels) by_name[p.name] = p;
  // Sizes survive, the control point counts toward the box (50 + 16 cm).
  EXPECT_NEAR((by_name["p4"].high - by_name["p4"].low).x(), 80, 1e-3);
  EXPECT_NEAR((by_name["p4"].high - by_name["p4"].low).y(), 6, 1e-3);
  EXPECT_NEAR((by_name["p2"].high - by_name["p2"].low).y(), 66, 1e-3);

  const std::vector<double> view = numbers_in(svg.substr(svg.find("viewBox=\""), 40));
  ASSERT_EQ(view.size(), 4u);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    EXPECT_GE(panels[i].low.minCoeff(), 0);
    EXPECT_LE(panels[i].high.x(), view[2]);
    EXPECT_LE(panels[i].high.y(), view[3]);
    for (std::size_t j = i + 1; j < panels.size(); ++j) {
      const bool apart = panels[i].high.x() <= panels[j].low.x() || panels[j].high.x() <= panels[i].low.x() ||
                         panels[i].high.y() <= panels[j].low.y() || panels[j].high.y() <= panels[i].low.y();
      EXPECT_TRUE(apart) << panels[i].name << " overlaps " << panels[j].name;
    }
  }

  // Upright: the panel's top edge (y = h) is drawn above (smaller page y) its bottom edge.
  const std::regex bottom(R"re(data-panel="p0" data-edge="0" stroke="#000000" d="M [0-9.]+ ([0-9.]+))re");
  const std::regex top(R"re(data-panel="p0" data-edge="2" stroke="#000000" d="M [0-9.]+ ([0-9.]+))re");
  std::smatch b, t;
  ASSERT_TRUE(std::regex_search(svg, b, bottom));
  ASSERT_TRUE(std::regex_search(svg, t, top));
  EXPECT_NEAR(std::stod(b[1]) - std::stod(t[1]), 70, 1e-9);
}

TEST(Svg, ManyStitchesGetDistinctColours) {
  Pattern pattern;
  for (int i = 0; i < 12; ++i) pattern.panels.push_back(test::rectangle("p" + std::to_string(i), 10, 10));
  for (int i = 0; i < 12; ++i)
    pattern.stitches.push_back({{"p" + std::to_string(i), 1}, {"p" + std::to_string((i + 1) % 12), 3}});
  for (int i = 0; i < 12; ++i)
    pattern.stitches.push_back({{"p" + std::to_string(i), 0}, {"p" + std::to_string((i + 1) % 12), 2}});
  const std::string svg = draw_svg(pattern);
  std::set<std::string> colours;
  for (int i = 0; i < 12; ++i) {
    const std::string next = "p" + std::to_string((i + 1) % 12);
    EXPECT_EQ(stroke_of(svg, "p" + std::to_string(i), 1), stroke_of(svg, next, 3));
    EXPECT_EQ(stroke_of(svg, "p" + std::to_string(i), 0), stroke_of(svg, next, 2));
    colours.insert(stroke_of(svg, "p" + std::to_string(i), 1));
    colours.insert(stroke_of(svg, "p" + std::to_string(i), 0));
  }
  EXPECT_EQ(colours.size(), 24u);
  EXPECT_EQ(colours.count("#000000"), 0u);
}

TEST(Svg, NamesAreEscapedAndFileIsWritten) {
  Pattern pattern;
  pattern.panels = {test::rectangle("a<b&c", 10, 10)};
  const std::string svg = draw_svg(pattern);
  EXPECT_NE(svg.find(">a&lt;b&amp;c</text>"), std::string::npos);
  EXPECT_EQ(svg.find("a<b"), std::string::npos);
  test::ScratchDir dir;
  write_svg(pattern, dir.path() / "pattern.svg");
  EXPECT_EQ(test::read_text(dir.path() / "pattern.svg"), svg);
}

}  // namespace
}  // namespace nt
