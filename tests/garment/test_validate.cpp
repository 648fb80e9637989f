// SPDX-License-Identifier: BSD-3-Clause
#include "garment/validate.hpp"

#include "garment/errors.hpp"
#include "test_support.hpp"

#include <limits>

namespace nt {
namespace {

Pattern two_rectangles() {
  Pattern pattern;
  pattern.panels = {test::rectangle("front", 40, 60), test::rectangle("back", 40, 60)};
  pattern.stitches = {{{"front", 1}, {"back", 3}}, {{"front", 3}, {"back", 1}}};
  return pattern;
}

bool has_problem(const Pattern& pattern, const std::string& text) {
  for (const std::string& problem : validation_problems(pattern))
    if (problem.find(text) != std::string::npos) return true;
  return false;
}

std::string all_problems(const Pattern& pattern) {
  std::string out;
  for (const std::string& problem : validation_problems(pattern)) out += problem + "\n";
  return out;
}

TEST(Validate, ValidPatternHasNoProblems) {
  EXPECT_TRUE(validation_problems(two_rectangles()).empty()) << all_problems(two_rectangles());
  EXPECT_NO_THROW(validate(two_rectangles(), "x"));
}

TEST(Validate, OpenLoop) {
  Pattern pattern = two_rectangles();
  pattern.panels[0].edges[2].end = 0;  // (40,60) -> (0,0), then edge 3 starts at vertex 3
  const std::string message = test::message_of<PatternError>([&] { validate(pattern, "spec.json"); });
  EXPECT_EQ(message,
            "spec.json: pattern.panels.front.edges[3]: starts at vertex 3, but edges[2] ends at vertex 0 "
            "(the loop is not closed)");
}

TEST(Validate, MissingStitchPanelAndEdge) {
  Pattern pattern = two_rectangles();
  pattern.stitches[0].b.panel = "ghost";
  pattern.stitches[1].b.edge = 4;
  EXPECT_TRUE(has_problem(pattern, "pattern.stitches[0][1].panel: no panel named 'ghost'")) << all_problems(pattern);
  EXPECT_TRUE(has_problem(pattern, "pattern.stitches[1][1].edge: panel 'back' has no edge 4 (it has 4 edges)"))
      << all_problems(pattern);
  const std::string message = test::message_of<PatternError>([&] { validate(pattern, "spec.json"); });
  EXPECT_EQ(message.rfind("spec.json: 2 problems:\n  pattern.stitches[0][1]", 0), 0u) << message;
}

TEST(Validate, EdgeInTwoStitchesAndSelfStitch) {
  Pattern pattern = two_rectangles();
  pattern.stitches.push_back({{"back", 0}, {"front", 3}});
  pattern.stitches.push_back({{"back", 2}, {"back", 2}});
  EXPECT_TRUE(has_problem(pattern, "pattern.stitches[2]: edge 3 of panel 'front' is already in pattern.stitches[1]"))
      << all_problems(pattern);
  EXPECT_TRUE(has_problem(pattern, "pattern.stitches[3]: stitches edge 2 of panel 'back' to itself"))
      << all_problems(pattern);
  EXPECT_EQ(validation_problems(pattern).size(), 2u) << all_problems(pattern);
}

TEST(Validate, EdgeCounts) {
  Pattern pattern;
  Panel two;
  two.name = "two";
  two.vertices = {{0, 0}, {10, 0}};
  two.edges = {{0, 1, false, {0, 0}}, {1, 0, false, {0, 0}}};
  pattern.panels = {two};
  EXPECT_TRUE(has_problem(pattern, "pattern.panels.two.edges: 2 edges cannot enclose an area (need at least 3"));
  pattern.panels[0].edges[1].curved = true;  // a straight edge and a curve: a D shape
  pattern.panels[0].edges[1].curvature = {0.5, 0.5};
  EXPECT_TRUE(validation_problems(pattern).empty()) << all_problems(pattern);
  pattern.panels[0].edges.erase(pattern.panels[0].edges.begin());  // only the curve is left
  EXPECT_TRUE(has_problem(pattern, "1 edges cannot enclose an area (need at least 2, one of them curved)"))
      << all_problems(pattern);
}

TEST(Validate, VerticesNumbersAndNames) {
  Pattern pattern = two_rectangles();
  pattern.panels[0].edges[1].end = 5;
  pattern.panels[1].vertices[2].x() = std::numeric_limits<double>::quiet_NaN();
  pattern.panels[1].rotation_deg.z() = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(
      has_problem(pattern, "pattern.panels.front.edges[1].endpoints: vertex 5 does not exist (panel has 4 vertices)"));
  EXPECT_TRUE(has_problem(pattern, "pattern.panels.back.vertices[2]: not a finite number"));
  EXPECT_TRUE(has_problem(pattern, "pattern.panels.back.rotation: not a finite number"));

  Pattern twins = two_rectangles();
  twins.panels[1].name = "front";
  twins.stitches.clear();
  EXPECT_TRUE(has_problem(twins, "pattern.panels.front: two panels have this name"));

  Pattern degenerate = two_rectangles();
  degenerate.panels[0].vertices[1] = degenerate.panels[0].vertices[0];
  EXPECT_TRUE(has_problem(degenerate, "pattern.panels.front.edges[0]: has zero length"));
}

TEST(Validate, CoordinatesAKilometreAwayAndEmptyPatternsAreRefused) {
  Pattern far = two_rectangles();
  far.panels[0].translation.y() = 1e200;  // once crashed the simulator
  far.panels[1].vertices[3].x() = -2e5;
  EXPECT_TRUE(has_problem(
      far, "pattern.panels.front.translation: 1e+200 cm is out of range (at most 100000 cm from the origin)"))
      << all_problems(far);
  EXPECT_TRUE(has_problem(far, "pattern.panels.back.vertices[3]: 200000 cm is out of range")) << all_problems(far);
  Pattern near = two_rectangles();
  near.panels[0].translation.y() = 99999;
  EXPECT_TRUE(validation_problems(near).empty()) << all_problems(near);
  EXPECT_EQ(all_problems(Pattern{}), "pattern.panels: the pattern has no panels\n");
}

TEST(Validate, OnePanelPerClassAndPanelOrder) {
  Pattern pattern = two_rectangles();
  pattern.panels[0].panel_class = "top_front";
  pattern.panels[1].panel_class = "top_front";
  EXPECT_TRUE(
      has_problem(pattern, "pattern.panels.back.panel_class: class 'top_front' is already the class of panel 'front'"));

  Pattern ordered = two_rectangles();
  ordered.panel_order = {"front", "front", "sleeve"};
  EXPECT_TRUE(has_problem(ordered, "pattern.panel_order[1]: 'front' is listed twice"));
  EXPECT_TRUE(has_problem(ordered, "pattern.panel_order[2]: no panel named 'sleeve'"));
  EXPECT_TRUE(has_problem(ordered, "pattern.panel_order: does not list panel 'back'"));
}

}  // namespace
}  // namespace nt
