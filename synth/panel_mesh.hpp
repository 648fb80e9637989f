// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Triangle meshes of a pattern's panels for cloth simulation: each panel is
// triangulated on its own in panel space (CGAL constrained Delaunay + Delaunay
// refinement that never splits the boundary), its vertices placed in 3D by the
// panel placement. Boundaries are sampled by arc length; both edges of a stitch
// get the same number of vertices, so the stitch pairs them one to one.
//
//   GarmentMesh mesh = mesh_pattern(pattern, PanelMeshOptions{1.75});
//   for (auto [i, j] : mesh.stitch_pairs) ...   // vertex i is sewn to vertex j

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "garment/pattern.hpp"
#include "synth/cloth.hpp"

namespace nt::synth {

struct PanelMeshOptions {
  double edge_cm = 1.75;  // boundary spacing; interior edges at most max_edge_ratio * edge_cm
  double max_edge_ratio = 1.15;
  double aspect_bound = 0.125;  // CGAL's B = 1 / (4 sin^2(min angle)): 0.125 is about 20.7 degrees
  // True: every panel's normal R * z faces away from the body, as synth/
  // builds them (tested), so the two edges of every stitch run in opposite
  // directions (loops are counter-clockwise). False: guess each seam with
  // stitch_runs_reversed, for patterns placed some other way.
  bool panels_face_outward = true;
};

struct GarmentMesh {
  std::vector<Eigen::Vector3d> vertices;   // world, cm: the initial layout
  std::vector<Eigen::Vector2d> rest;       // panel space, cm: the rest shape
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise in panel space: normals face R * z
  std::vector<int> vertex_panel;           // index into panel_names (= pattern.panels)
  std::vector<std::string> panel_names;
  // [panel][edge]: the mesh vertices along the edge, from its start to its end.
  std::vector<std::vector<std::vector<int>>> edge_vertices;
  std::vector<std::pair<int, int>> stitch_pairs;  // sewn vertex pairs, per stitch, in order
  std::vector<int> pair_stitch;                   // per sewn pair, the index of its stitch in the pattern
  std::vector<std::string> stitch_labels;         // per stitch of the pattern, in words, for messages

  // One label per vertex: the name of its panel (the dataset's segmentation file).
  std::vector<std::string> segmentation() const;
};

// Number of segments per edge ([panel][edge]): length / edge_cm rounded, at
// least 1; the two edges of a stitch get the count of the longer one.
std::vector<std::vector<int>> edge_segment_counts(const Pattern& pattern, double edge_cm);

// A guess whether the stitch sews the start of edge a to the end of edge b.
// Loops run counter-clockwise seen from the side their normal R * z points to,
// so two panels facing the same way run along a shared seam in opposite
// directions, as the faces of an oriented surface do, and panels facing
// opposite ways in the same direction. Which way a panel faces is judged from
// the body's vertical axis (X = Z = 0): right for the torso, legs and head, not
// to be trusted for a sleeve on an arm reaching forward.
bool stitch_runs_reversed(const Pattern& pattern, const Stitch& stitch);

// `count` + 1 points along the edge at equal arc-length steps, both ends included.
std::vector<Eigen::Vector2d> sample_edge_by_arc_length(const Panel& panel, int edge, int count);

// PatternError naming the panel when a panel cannot be triangulated (e.g. its
// sampled boundary crosses itself).
GarmentMesh mesh_pattern(const Pattern& pattern, const PanelMeshOptions& options = {});

// The mesh as cloth to drape: rest shape = the flat panels (z = 0).
ClothMesh cloth_mesh(const GarmentMesh& mesh);

}  // namespace nt::synth
