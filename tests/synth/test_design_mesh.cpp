// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <set>

#include "garment/geometry.hpp"
#include "garment/placement.hpp"
#include "garment/specification.hpp"
#include "garment/svg.hpp"
#include "synth/design_panel.hpp"
#include "synth/panel_mesh.hpp"
#include "test_design_support.hpp"

namespace nt::synth {
namespace {

using test::shipped_types;

double area2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Arc-length share along the true edge curve of each of the edge's mesh
// vertices (nearest of 4000 dense samples).
std::vector<double> arc_shares(const GarmentMesh& mesh, const Panel& panel, int edge, const std::vector<int>& ids) {
  const auto dense = sample_edge(panel, edge, 4001);
  std::vector<double> arc{0};
  for (std::size_t i = 1; i < dense.size(); ++i) arc.push_back(arc.back() + (dense[i] - dense[i - 1]).norm());
  std::vector<double> shares;
  for (int id : ids) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < dense.size(); ++i)
      if ((dense[i] - mesh.rest[id]).norm() < (dense[best] - mesh.rest[id]).norm()) best = i;
    EXPECT_LT((dense[best] - mesh.rest[id]).norm(), 0.01) << "boundary vertex off its edge";
    shares.push_back(arc[best] / arc.back());
  }
  return shares;
}

class MeshOfEachType : public ::testing::TestWithParam<std::size_t> {};

void check_mesh(const std::string& type_name, const Pattern& pattern);

TEST_P(MeshOfEachType, TrianglesAreSizedCoverThePanelsAndSeamsPairUp) {
  const GarmentType& type = shipped_types().at(GetParam());
  check_mesh(type.name, sample_pattern(type, 11, Landmarks{}));
  check_mesh(type.name + " on the shipped body", sample_pattern(type, 12, test::shipped_body_landmarks()));
}

void check_mesh(const std::string& type_name, const Pattern& pattern) {
  const GarmentMesh mesh = mesh_pattern(pattern, PanelMeshOptions{1.75});
  SCOPED_TRACE(type_name);
  ASSERT_EQ(mesh.rest.size(), mesh.vertices.size());
  ASSERT_EQ(mesh.segmentation().size(), mesh.vertices.size());

  std::vector<double> area(pattern.panels.size(), 0.0);
  double shortest = 1e9, longest = 0;
  for (const auto& t : mesh.triangles) {
    const int p = mesh.vertex_panel[t[0]];
    ASSERT_EQ(mesh.vertex_panel[t[1]], p);
    ASSERT_EQ(mesh.vertex_panel[t[2]], p);
    const double a = area2(mesh.rest[t[0]], mesh.rest[t[1]], mesh.rest[t[2]]);
    EXPECT_GT(a, 0);  // counter-clockwise in panel space
    area[p] += a / 2;
    // The 3D triangle keeps its rest shape and faces the panel's normal.
    const Panel& panel = pattern.panels[p];
    const Eigen::Vector3d n =
        (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    EXPECT_NEAR(n.norm(), a, 1e-6 * std::max(1.0, a));
    EXPECT_GT(n.dot(panel_rotation(panel).col(2)), 0);
    for (int k = 0; k < 3; ++k) {
      const double l = (mesh.rest[t[k]] - mesh.rest[t[(k + 1) % 3]]).norm();
      shortest = std::min(shortest, l);
      longest = std::max(longest, l);
    }
  }
  // 1.75 cm boundary steps, interior edges up to 2 cm, angles of 20 degrees or more.
  EXPECT_GE(shortest, 0.8);
  EXPECT_LE(longest, 2.8);
  std::cout << "[ mesh     ] " << type_name << ": " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
            << " triangles, " << mesh.stitch_pairs.size() << " stitch pairs, edges " << shortest << " to " << longest
            << " cm\n";
  for (std::size_t p = 0; p < pattern.panels.size(); ++p)
    EXPECT_NEAR(area[p], signed_area(pattern.panels[p]), 0.015 * signed_area(pattern.panels[p]))
        << pattern.panels[p].name;

  // The refinement never split the boundary: the mesh's border edges are exactly
  // the consecutive boundary samples, panel by panel.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  std::set<std::pair<int, int>> border, sampled;
  for (const auto& [edge, count] : uses)
    if (count == 1) border.insert(edge);
  for (const auto& panel_edges : mesh.edge_vertices)
    for (const auto& ids : panel_edges)
      for (std::size_t i = 1; i < ids.size(); ++i) sampled.insert(std::minmax(ids[i - 1], ids[i]));
  EXPECT_EQ(border, sampled);

  std::size_t pairs = 0;
  for (const auto& s : pattern.stitches) {
    int pa = 0, pb = 0;
    for (std::size_t p = 0; p < pattern.panels.size(); ++p) {
      if (pattern.panels[p].name == s.a.panel) pa = static_cast<int>(p);
      if (pattern.panels[p].name == s.b.panel) pb = static_cast<int>(p);
    }
    const auto& va = mesh.edge_vertices[pa][s.a.edge];
    const auto& vb = mesh.edge_vertices[pb][s.b.edge];
    ASSERT_EQ(va.size(), vb.size());
    ASSERT_GE(va.size(), 2u);
    // Boundary vertices lie on their edge: the first and last at its ends.
    EXPECT_LT((mesh.rest[va.front()] - pattern.panels[pa].vertices[pattern.panels[pa].edges[s.a.edge].start]).norm(),
              1e-9);
    EXPECT_LT((mesh.rest[va.back()] - pattern.panels[pa].vertices[pattern.panels[pa].edges[s.a.edge].end]).norm(),
              1e-9);
    const auto sa = arc_shares(mesh, pattern.panels[pa], s.a.edge, va);
    const auto sb = arc_shares(mesh, pattern.panels[pb], s.b.edge, vb);
    for (std::size_t i = 0; i < va.size(); ++i) {
      const auto [x, y] = mesh.stitch_pairs[pairs + i];
      EXPECT_EQ(x, va[i]);
      EXPECT_EQ(mesh.pair_stitch[pairs + i], &s - pattern.stitches.data());  // each pair knows its stitch
      // Paired vertices sit at the same arc-length share, counted from the sewn-together ends.
      const std::size_t j = std::find(vb.begin(), vb.end(), y) - vb.begin();
      ASSERT_LT(j, vb.size());
      EXPECT_NEAR(sa[i], 1 - sb[j], 2e-3);
    }
    pairs += va.size();
  }
  EXPECT_EQ(pairs, mesh.stitch_pairs.size());
  EXPECT_EQ(mesh.pair_stitch.size(), pairs);
  ASSERT_EQ(mesh.stitch_labels.size(), pattern.stitches.size());
  EXPECT_EQ(mesh.stitch_labels[0],
            "stitch 0: " + pattern.stitches[0].a.panel + " edge " + std::to_string(pattern.stitches[0].a.edge) +
                " to " + pattern.stitches[0].b.panel + " edge " + std::to_string(pattern.stitches[0].b.edge));
  // The initial layout keeps sewn vertices within reach of each other.
  double farthest = 0;
  for (const auto& [i, j] : mesh.stitch_pairs)
    farthest = std::max(farthest, (mesh.vertices[i] - mesh.vertices[j]).norm());
  std::cout << "[ mesh     ] " << type_name << ": sewn vertices at most " << farthest << " cm apart\n";
  EXPECT_LT(farthest, 40.0);
}

INSTANTIATE_TEST_SUITE_P(AllTypes, MeshOfEachType, ::testing::Range<std::size_t>(0, 19),
                         [](const auto& info) { return shipped_types().at(info.param).name; });

Panel square(const std::string& name, double x0) {
  Panel p;
  p.name = name;
  p.vertices = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (int i = 0; i < 4; ++i) p.edges.push_back(Edge{i, (i + 1) % 4});
  p.translation = {x0, 100, 15};
  return p;
}

// Two panels side by side, both facing +Z: the right edge of the left one
// (running up) is sewn to the left edge of the right one (running down).
TEST(PanelMesh, ParallelSeamPairsNeighbouringVertices) {
  Pattern pattern;
  pattern.panels = {square("a", 0), square("b", 10.5)};
  pattern.stitches = {{{"a", 1}, {"b", 3}}};
  EXPECT_TRUE(stitch_runs_reversed(pattern, pattern.stitches[0]));
  const GarmentMesh mesh = mesh_pattern(pattern, PanelMeshOptions{1.75});
  ASSERT_EQ(mesh.stitch_pairs.size(), 7u);  // 10 cm / 1.75 cm = 6 segments
  for (const auto& [i, j] : mesh.stitch_pairs) EXPECT_NEAR((mesh.vertices[i] - mesh.vertices[j]).norm(), 0.5, 1e-9);

  // Turn b around to face the body (-Z): its right edge in panel space (edge 1,
  // running up) is now the one next to a, running the same way as a's edge 1.
  Pattern turned = pattern;
  turned.panels[1].rotation_deg = {0, 180, 0};
  turned.panels[1].translation = {20.5, 100, 15};
  turned.stitches = {{{"a", 1}, {"b", 1}}};
  EXPECT_FALSE(stitch_runs_reversed(turned, turned.stitches[0]));
  PanelMeshOptions guess;
  guess.panels_face_outward = false;
  const GarmentMesh turned_mesh = mesh_pattern(turned, guess);
  ASSERT_EQ(turned_mesh.stitch_pairs.size(), 7u);
  for (const auto& [i, j] : turned_mesh.stitch_pairs)
    EXPECT_NEAR((turned_mesh.vertices[i] - turned_mesh.vertices[j]).norm(), 0.5, 1e-9);
}

TEST(PanelMesh, StitchedEdgesShareTheLongerEdgesCount) {
  Pattern pattern;
  pattern.panels = {square("a", 0), square("b", 20)};
  pattern.panels[1].vertices = {{0, 0}, {10, 0}, {10, 4}, {0, 4}};
  pattern.stitches = {{{"a", 0}, {"b", 1}}};
  const auto counts = edge_segment_counts(pattern, 2.0);
  EXPECT_EQ(counts[0], (std::vector<int>{5, 5, 5, 5}));
  EXPECT_EQ(counts[1], (std::vector<int>{5, 5, 5, 2}));
}

TEST(PanelMesh, ArcLengthSamplesAreEvenAlongACurve) {
  Panel p = square("c", 0);
  p.edges[0].curved = true;
  p.edges[0].curvature = {0.2, -0.4};  // a lopsided bulge: parameter steps are uneven
  const auto pts = sample_edge_by_arc_length(p, 0, 8);
  ASSERT_EQ(pts.size(), 9u);
  std::vector<double> steps;
  for (std::size_t i = 1; i < pts.size(); ++i) steps.push_back((pts[i] - pts[i - 1]).norm());
  const double mean = edge_length(p, 0) / 8;
  for (double s : steps) EXPECT_NEAR(s, mean, 0.01 * mean);
}

// Writes one SVG per type where NT_DESIGN_SVG_DIR says, for people to look at.
TEST(DesignSvg, WritesOneSamplePerTypeWhenAsked) {
  const char* dir = std::getenv("NT_DESIGN_SVG_DIR");
  if (dir == nullptr) GTEST_SKIP() << "set NT_DESIGN_SVG_DIR to write the SVGs";
  std::filesystem::create_directories(dir);
  for (const auto& type : shipped_types()) {
    const auto file = std::filesystem::path(dir) / (type.name + ".svg");
    const Pattern pattern = sample_pattern(type, 1, Landmarks{});
    write_svg(pattern, file);
    write_specification(pattern, std::filesystem::path(dir) / (type.name + "_specification.json"));
    EXPECT_TRUE(std::filesystem::exists(file));
  }
}

}  // namespace
}  // namespace nt::synth
