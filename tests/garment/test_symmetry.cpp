// SPDX-License-Identifier: BSD-3-Clause
// Symmetry post-processing: mirror pairs averaged, nearly symmetric panels
// made symmetric, stitched edges made equally long.
#include "garment/edge_loops.hpp"
#include "garment/geometry.hpp"
#include "garment/placement.hpp"
#include "garment/symmetry.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  SymmetryOptions shapes_only;
  shapes_only.placements = false;
  const SymmetryReport r = symmetrize(pattern, shapes_only);
  ASSERT_EQ(r.pairs.size(), 1u);
  const Panel& left = pattern.panels[0];
  const Panel& right = pattern.panels[1];
  EXPECT_LT(gap(relative(left), relative(mirrored(right))), 1e-9);
  EXPECT_NEAR(left.edges[1].curvature.x(), 0.4, 1e-12);
  // Closer to the truth than either input side.
  EXPECT_LT(gap(relative(left), relative(truth)), gap(relative(a), relative(truth)));
  EXPECT_LT(gap(relative(mirrored(right)), relative(truth)), gap(relative(mirrored(b)), relative(truth)));
  // Without `placements`, the first vertex of each loop stays where it was in 3D.
  EXPECT_NEAR((world(left)[size_t(left.edges[0].start)] - world(a)[size_t(a.edges[0].start)]).norm(), 0, 1e-9);

  // Not a pair when the 3D places do not mirror each other.
  Pattern apart;
  apart.panels = {a, b};
  apart.panels[1].translation.y() -= 40;
  EXPECT_TRUE(symmetrize(apart, SymmetryOptions{}).pairs.empty());
  EXPECT_EQ(apart.panels[0].vertices, a.vertices);
}

TEST(Symmetry, APairIsPlacedAsMirrorImagesBetweenItsTwoPredictions) {
  const Panel truth = left_sleeve();
  Panel a = truth, b = mirrored(truth);
  b.name = b.panel_class = "sleeve_rf";
  // Each side placed wrong in its own way: moved and turned.
  a.translation += Eigen::Vector3d(1.5, -2.0, 0.8);
  a.rotation_deg += Eigen::Vector3d(4, -3, 2);
  b.translation += Eigen::Vector3d(-0.5, 3.0, -1.6);
  b.rotation_deg += Eigen::Vector3d(-3, 5, -1);
  Pattern pattern;
  pattern.panels = {a, b};
  ASSERT_EQ(symmetrize(pattern, SymmetryOptions{}).pairs.size(), 1u);
  const Panel& left = pattern.panels[0];
  const Panel& right = pattern.panels[1];
  // Exact mirror images in 3D, vertex by vertex (the right one mirrored is the left).
  const Panel right_mirrored = mirrored(right);
  const auto wl = world(left);
  double worst = 0, error = 0, error_a = 0, error_b = 0;
  for (size_t k = 0; k < left.edges.size(); ++k) {
    const Eigen::Vector3d l = wl[size_t(left.edges[k].start)];
    const Eigen::Vector3d r = to_world(right_mirrored, right_mirrored.vertices[size_t(right_mirrored.edges[k].start)]);
    worst = std::max(worst, (l - r).norm());
    const Eigen::Vector3d t = to_world(truth, truth.vertices[size_t(truth.edges[k].start)]);
    error += (l - t).norm();
    error_a += (to_world(a, a.vertices[size_t(a.edges[k].start)]) - t).norm();
    const Panel bm = mirrored(b);
    error_b += (to_world(bm, bm.vertices[size_t(bm.edges[k].start)]) - t).norm();
  }
  EXPECT_LT(worst, 1e-9);
  // Closer to where the truth is than either prediction.
  EXPECT_LT(error, error_a);
  EXPECT_LT(error, error_b);
  // Its centre is the mean of the two predicted centres (the right one mirrored).
  auto centre = [](const Panel& p) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& v : world(p)) sum += v;
    return Eigen::Vector3d(sum / double(p.vertices.size()));
  };
  const Eigen::Vector3d expected = 0.5 * (centre(a) + Eigen::Vector3d(-1, 1, 1).asDiagonal() * centre(b));
  EXPECT_LT((centre(left) - expected).norm(), 1e-9);
}

TEST(Symmetry, NearlySymmetricPanelBecomesSymmetricOthersStay) {
  Pattern pattern;
  Panel front = loop("skirt_front", {{0, 0}, {40, 0}, {35.8, 50}, {5, 50.5}});       // 0.8 cm off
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
  o.stitches = false;
  const SymmetryReport r = symmetrize(pattern, o);
  EXPECT_EQ(r.stitches_equalized, 1);
  EXPECT_NEAR(edge_length(pattern.panels[0], 1), 32.0, 1e-9);
  EXPECT_NEAR(edge_length(pattern.panels[1], 1), 32.0, 1e-9);
}

TEST(Symmetry, StitchedEdgesStayUnevenWhereAnOutlineWouldCrossItself) {
  // A sliver whose slanted top (edge 2, 20.6 cm) is sewn to a 103 cm edge:
  // made 61.8 cm long about its middle, it would cut through the sliver's
  // bottom. Both edges keep their lengths, and the stitch is not counted.
  Pattern pattern;
  pattern.panels = {loop("wb_front", {{0, 0}, {40, 0}, {30, 6}, {10, 1}}),
                    loop("top_front", {{0, 0}, {103, 0}, {103, 10}, {0, 10}})};
  pattern.stitches = {{{"wb_front", 2}, {"top_front", 0}}};
  const Pattern before = pattern;
  ASSERT_NEAR(edge_length(before.panels[0], 2), std::sqrt(425.0), 1e-9);
  ASSERT_FALSE(outline_crosses_itself(before.panels[0]));
  SymmetryOptions o;
  o.self = false;
  o.stitches = false;
  const SymmetryReport r = symmetrize(pattern, o);
  EXPECT_EQ(r.stitches_equalized, 0);
  EXPECT_EQ(pattern.panels, before.panels);
  // Scaled as the other stitches are, the sliver would cross itself.
  Panel scaled = before.panels[0];
  const Eigen::Vector2d mid = 0.5 * (scaled.vertices[2] + scaled.vertices[3]);
  for (int v : {2, 3}) scaled.vertices[size_t(v)] = mid + 3.0 * (scaled.vertices[size_t(v)] - mid);
  EXPECT_TRUE(outline_crosses_itself(scaled));
}

// A tee-like pattern: a symmetric front and back (the back turned to face
// backwards, as the dataset places it) and a left-right pair of sleeves.
Pattern tee() {
  Pattern t;
  Panel front = loop("top_front", {{0, 0}, {40, 0}, {40, 50}, {30, 60}, {10, 60}, {0, 50}});
  front.translation = {-20, 90, 10};
  Panel back = front;
  back.name = back.panel_class = "top_back";
  back.translation = {20, 90, -10};
  back.rotation_deg = {0, 180, 0};
  Panel left = loop("sleeve_lf", {{0, 0}, {20, 0}, {20, 15}, {0, 15}});
  left.translation = {20, 135, 0};
  Panel right = mirrored(left);
  right.name = right.panel_class = "sleeve_rf";
  t.panels = {front, back, left, right};
  return t;
}

TEST(Symmetry, EdgesMirrorAcrossTheBody) {
  const Pattern t = tee();
  // A symmetric panel's right side (edge 1) mirrors to its left side (edge 5);
  // its hem (edge 0) to itself.
  EXPECT_EQ(mirror_edge(t, {"top_front", 1})->edge, 5);
  EXPECT_EQ(mirror_edge(t, {"top_front", 5})->edge, 1);
  EXPECT_EQ(mirror_edge(t, {"top_front", 0})->edge, 0);
  // A pair's edges mirror onto the partner, where the mirrored 3D edge lies.
  for (int e = 0; e < 4; ++e) {
    const auto m = mirror_edge(t, {"sleeve_lf", e});
    ASSERT_TRUE(m);
    EXPECT_EQ(m->panel, "sleeve_rf");
    const Panel& l = *t.find("sleeve_lf");
    const Panel& r = *t.find("sleeve_rf");
    const Eigen::Vector3d mid = 0.5 * (to_world(l, l.vertices[size_t(l.edges[size_t(e)].start)]) +
                                       to_world(l, l.vertices[size_t(l.edges[size_t(e)].end)]));
    const Eigen::Vector3d mirrored_mid = 0.5 * (to_world(r, r.vertices[size_t(r.edges[size_t(m->edge)].start)]) +
                                                to_world(r, r.vertices[size_t(r.edges[size_t(m->edge)].end)]));
    EXPECT_LT((mirrored_mid - Eigen::Vector3d(-mid.x(), mid.y(), mid.z())).norm(), 1e-9) << e;
    EXPECT_EQ(mirror_edge(t, *m)->edge, e);
  }
  // No mirror image: a class without its partner, or a panel far from symmetric.
  Pattern lone = t;
  lone.panels.pop_back();
  EXPECT_FALSE(mirror_edge(lone, {"sleeve_lf", 0}));  // a sleeve is not its own mirror image
  Pattern skew = t;
  skew.panels[0].vertices[3].x() += 20;
  EXPECT_FALSE(mirror_edge(skew, {"top_front", 1}));
}

TEST(Symmetry, AStitchFoundOnOneSideIsAddedOnTheOther) {
  Pattern t = tee();
  // Side seams: the front's right side (1) to the back's edge at the same
  // place; found on one side only. The sleeve's seam likewise.
  const EdgeRef back_right = *mirror_edge(t, {"top_back", 1});  // the back faces the other way
  t.stitches = {{{"top_front", 1}, back_right}, {{"sleeve_lf", 3}, {"top_front", 2}}};
  SymmetryOptions o;
  o.stitch_lengths = false;
  const SymmetryReport r = symmetrize(t, o);
  ASSERT_EQ(r.stitches_added.size(), 2u);
  ASSERT_EQ(t.stitches.size(), 4u);
  EXPECT_EQ(t.stitches[2].a.panel, "top_front");
  EXPECT_EQ(t.stitches[2].a.edge, 5);
  EXPECT_EQ(t.stitches[2].b.panel, "top_back");
  EXPECT_EQ(t.stitches[2].b.edge, 1);
  EXPECT_EQ(t.stitches[3].a.panel, "sleeve_rf");
  EXPECT_EQ(t.stitches[3].b.panel, "top_front");
  EXPECT_EQ(t.stitches[3].b.edge, 4);
  // Once both sides are sewn nothing more is added; an edge already in a stitch is not reused.
  EXPECT_TRUE(symmetrize(t, o).stitches_added.empty());
  Pattern busy = tee();
  busy.stitches = {{{"top_front", 1}, back_right}, {{"top_front", 5}, {"sleeve_lf", 0}}};
  EXPECT_TRUE(symmetrize(busy, o).stitches_added.empty());  // both mirror images need the front's edge 1 or 5
  EXPECT_EQ(busy.stitches.size(), 2u);
  // Off: the stitches stay as found.
  Pattern off = tee();
  off.stitches = {{{"top_front", 1}, back_right}};
  o.stitches = false;
  EXPECT_TRUE(symmetrize(off, o).stitches_added.empty());
  EXPECT_EQ(off.stitches.size(), 1u);
}

// A jacket's front half read without its other half gets it as its mirror
// image; two front halves each as wide as the back are one front; a whole
// front and a pair of halves stay as they are.
TEST(Symmetry, FrontHalvesAreSettledByTheFrontsWidth) {
  auto garment = [](double front_width, bool left) {
    Pattern p;
    Panel front = loop("top_front", {{0, 0}, {front_width, 0}, {front_width, 50}, {0, 50}});
    front.translation = {-front_width - 1, 100, 12};
    front.rotation_deg = {0, 10, 0};
    p.panels.push_back(loop("top_back", {{0, 0}, {44, 0}, {44, 52}, {0, 52}}));
    p.panels.push_back(front);
    p.panels.push_back(loop("sleeve_lf", {{0, 0}, {30, 2}, {28, 20}, {3, 16}}));
    if (left) {
      Panel l = mirrored(front);
      l.name = l.panel_class = "top_front_left";
      p.panels.push_back(l);
    }
    return p;
  };
  auto names = [](const Pattern& p) {
    std::vector<std::string> out;
    for (const Panel& q : p.panels) out.push_back(q.name);
    return out;
  };

  Pattern half = garment(22, false);
  const FrontHalves h = settle_front_halves(half, 0.75);
  EXPECT_EQ(h.change, FrontHalves::Change::added);
  EXPECT_EQ(h.describe(), "top_front_left added (the front 0.50 of the back's width)");
  ASSERT_EQ(names(half), (std::vector<std::string>{"top_back", "top_front", "top_front_left", "sleeve_lf"}));
  const Panel& added = half.panels[2];
  EXPECT_EQ(added.panel_class, "top_front_left");
  // The mirror image in x = 0: every 3D corner of the front mirrored is one of the added half's.
  for (const auto& v : world(half.panels[1])) {
    const Eigen::Vector3d m(-v.x(), v.y(), v.z());
    double nearest = 1e9;
    for (const auto& w : world(added)) nearest = std::min(nearest, (w - m).norm());
    EXPECT_LT(nearest, 1e-9) << v.transpose();
  }

  Pattern doubled = garment(40, true);
  doubled.panel_order = {"top_back", "top_front", "sleeve_lf", "top_front_left"};
  EXPECT_EQ(settle_front_halves(doubled, 0.75).describe(),
            "top_front_left dropped (the front 0.91 of the back's width)");
  EXPECT_EQ(names(doubled), (std::vector<std::string>{"top_back", "top_front", "sleeve_lf"}));
  EXPECT_EQ(doubled.panel_order, (std::vector<std::string>{"top_back", "top_front", "sleeve_lf"}));
  // The front is kept as it was.
  EXPECT_EQ(doubled.panels[1].vertices, garment(40, true).panels[1].vertices);

  // Exactly at the ratio the front is whole; an unusable left half counts as
  // there (it is dropped, not doubled).
  Pattern at = garment(33, false);
  EXPECT_EQ(settle_front_halves(at, 0.75).change, FrontHalves::Change::none);
  Pattern broken = garment(22, true);
  broken.panels.back().edges.resize(2);
  EXPECT_EQ(settle_front_halves(broken, 0.75).change, FrontHalves::Change::none);
  EXPECT_EQ(broken.panels.size(), 4u);

  Pattern jacket = garment(22, true), tee = garment(44, false);
  EXPECT_EQ(settle_front_halves(jacket, 0.75).change, FrontHalves::Change::none);
  EXPECT_EQ(jacket.panels.size(), 4u);
  EXPECT_EQ(settle_front_halves(tee, 0.75).describe(), "");
  EXPECT_EQ(tee.panels.size(), 3u);
  // Off, or without a back to measure against: nothing changes.
  Pattern off = garment(22, false);
  EXPECT_EQ(settle_front_halves(off, 0).change, FrontHalves::Change::none);
  EXPECT_EQ(off.panels.size(), 3u);
  off.panels.erase(off.panels.begin());
  EXPECT_EQ(settle_front_halves(off, 0.75).change, FrontHalves::Change::none);
  EXPECT_EQ(off.panels.size(), 2u);
}

}  // namespace
}  // namespace nt
