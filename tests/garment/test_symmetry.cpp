// Symmetry post-processing: mirror pairs averaged, nearly symmetric panels
// made symmetric, stitched edges made equally long.
#include "garment/edge_loops.hpp"
#include "garment/geometry.hpp"
#include "garment/placement.hpp"
#include "garment/symmetry.hpp"

#include <gtest/gtest.h>

namespace nt {
namespace {

Panel loop(const std::string& name, std::vector<Eigen::Vector2d> vertices) {
  Panel p;
  p.name = p.panel_class = name;
  p.vertices = std::move(vertices);
  for (int i = 0; i < int(p.vertices.size()); ++i) p.edges.push_back({i, (i + 1) % int(p.vertices.size())});
  normalize_edge_loop(p);
  return p;
}

// A sleeve-like quadrilateral on the body's left, tilted, with one curved edge.
Panel left_sleeve() {
  Panel p = loop("sleeve_lf", {{0, 0}, {30, 2}, {28, 20}, {3, 16}});
  p.edges[1].curved = true;
  p.edges[1].curvature = {0.4, 0.15};
  p.translation = {18, 120, 4};
  p.rotation_deg = {5, 20, -40};
  return p;
}

std::vector<Eigen::Vector3d> world(const Panel& p) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& v : p.vertices) out.push_back(to_world(p, v));
  return out;
}

std::vector<Eigen::Vector2d> relative(const Panel& p) {
  std::vector<Eigen::Vector2d> out;
  for (const Edge& e : p.edges) out.push_back(p.vertices[size_t(e.start)] - p.vertices[size_t(p.edges[0].start)]);
  return out;
}

double gap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

TEST(Symmetry, MirrorClasses) {
  EXPECT_EQ(mirror_class("sleeve_lf"), "sleeve_rf");
  EXPECT_EQ(mirror_class("sleeve_rb"), "sleeve_lb");
  EXPECT_EQ(mirror_class("pant_front_left"), "pant_front_right");
  EXPECT_EQ(mirror_class("skirt_back_right"), "skirt_back_left");
  EXPECT_EQ(mirror_class("top_front"), "top_front_left");
  EXPECT_EQ(mirror_class("top_back"), "");
  EXPECT_EQ(mirror_class("wb_front"), "");
}

TEST(Symmetry, MirroredPanelIsTheMirrorImageIn3D) {
  const Panel p = left_sleeve();
  std::vector<int> map;
  const Panel m = mirrored(p, &map);
  EXPECT_TRUE(edge_loop_is_normalized(m));
  const auto a = world(p), b = world(m);
  for (size_t i = 0; i < a.size(); ++i) {  // vertices keep their indices
    EXPECT_NEAR(b[i].x(), -a[i].x(), 1e-9);
    EXPECT_NEAR(b[i].y(), a[i].y(), 1e-9);
    EXPECT_NEAR(b[i].z(), a[i].z(), 1e-9);
  }
  // The curved edge keeps its control point, mirrored.
  const Eigen::Vector3d c = to_world(p, control_point(p, 1));
  const Eigen::Vector3d cm = to_world(m, control_point(m, map[1]));
  EXPECT_NEAR(cm.x(), -c.x(), 1e-9);
  EXPECT_NEAR((cm - Eigen::Vector3d(-c.x(), c.y(), c.z())).norm(), 0.0, 1e-9);
}

TEST(Symmetry, PairIsAveragedIntoExactMirrorImages) {
  const Panel truth = left_sleeve();
  Pattern pattern;
  Panel a = truth, b = mirrored(truth);
  b.name = b.panel_class = "sleeve_rf";
  // Independent errors on the two sides.
  a.vertices[1] += Eigen::Vector2d(1.0, -0.6);
  a.vertices[3] += Eigen::Vector2d(-0.4, 0.8);
  b.vertices[2] += Eigen::Vector2d(0.7, 0.5);
  pattern.panels = {a, b};
  const SymmetryReport r = symmetrize(pattern, SymmetryOptions{});
  ASSERT_EQ(r.pairs.size(), 1u);
  const Panel& left = pattern.panels[0];
  const Panel& right = pattern.panels[1];
  EXPECT_LT(gap(relative(left), relative(mirrored(right))), 1e-9);
  EXPECT_NEAR(left.edges[1].curvature.x(), 0.4, 1e-12);
  // Closer to the truth than either input side.
  EXPECT_LT(gap(relative(left), relative(truth)), gap(relative(a), relative(truth)));
  EXPECT_LT(gap(relative(mirrored(right)), relative(truth)), gap(relative(mirrored(b)), relative(truth)));
  // The first vertex of each loop stays where it was in 3D.
  EXPECT_NEAR((world(left)[size_t(left.edges[0].start)] - world(a)[size_t(a.edges[0].start)]).norm(), 0, 1e-9);

  // Not a pair when the 3D places do not mirror each other.
  Pattern apart;
  apart.panels = {a, b};
  apart.panels[1].translation.y() -= 40;
  EXPECT_TRUE(symmetrize(apart, SymmetryOptions{}).pairs.empty());
  EXPECT_EQ(apart.panels[0].vertices, a.vertices);
}

TEST(Symmetry, NearlySymmetricPanelBecomesSymmetricOthersStay) {
  Pattern pattern;
  Panel front = loop("skirt_front", {{0, 0}, {40, 0}, {35.8, 50}, {5, 50.5}});  // 0.8 cm off
  Panel jacket = loop("top_front", {{0, 0}, {25, 0}, {25, 60}, {12, 66}, {2, 45}});  // a jacket's half front
  pattern.panels = {front, jacket};
  const SymmetryReport r = symmetrize(pattern, SymmetryOptions{});
  ASSERT_EQ(r.self, std::vector<std::string>{"skirt_front"});
  const Panel& f = pattern.panels[0];
  EXPECT_LT(gap(relative(f), relative(mirrored(f))), 1e-9);
  EXPECT_NEAR(f.vertices[2].x() + f.vertices[3].x(), 40.0, 1e-9);  // symmetric about x = 20
  EXPECT_EQ(pattern.panels[1].vertices, jacket.vertices);

  SymmetryOptions off;
  off.self = false;
  Pattern untouched;
  untouched.panels = {front};
  EXPECT_TRUE(symmetrize(untouched, off).self.empty());
  EXPECT_EQ(untouched.panels[0].vertices, front.vertices);
}

TEST(Symmetry, StitchedEdgesBecomeEquallyLong) {
  Pattern pattern;
  pattern.panels = {loop("top_front", {{0, 0}, {40, 0}, {40, 30}, {0, 30}}),
                    loop("top_back", {{0, 0}, {40, 0}, {40, 34}, {0, 34}})};
  pattern.panels[1].translation = {0, 0, -20};
  // The right sides: 30 and 34 cm.
  pattern.stitches = {{{"top_front", 1}, {"top_back", 1}}};
  SymmetryOptions o;
  o.self = false;
  const SymmetryReport r = symmetrize(pattern, o);
  EXPECT_EQ(r.stitches_equalized, 1);
  EXPECT_NEAR(edge_length(pattern.panels[0], 1), 32.0, 1e-9);
  EXPECT_NEAR(edge_length(pattern.panels[1], 1), 32.0, 1e-9);
}

}  // namespace
}  // namespace nt
