// SPDX-License-Identifier: BSD-3-Clause
#include "synth/panel_mesh.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "garment/errors.hpp"
#include "garment/geometry.hpp"
#include "garment/placement.hpp"

namespace nt::synth {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Delaunay_mesh_vertex_base_2<Kernel>,
                                                 CGAL::Delaunay_mesh_face_base_2<Kernel>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;

int index_of_panel(const Pattern& pattern, const std::string& name) {
  for (std::size_t i = 0; i < pattern.panels.size(); ++i)
    if (pattern.panels[i].name == name) return static_cast<int>(i);
  throw PatternError("pattern '" + pattern.name + "': a stitch names the missing panel '" + name + "'");
}

// +1 when the panel's normal points away from the body's vertical axis.
int facing(const Panel& panel) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& v : panel.vertices) centre += to_world(panel, v);
  centre /= static_cast<double>(panel.vertices.size());
  const Eigen::Vector3d normal = panel_rotation(panel).col(2);
  return normal.dot(Eigen::Vector3d(centre.x(), 0, centre.z())) >= 0 ? 1 : -1;
}

struct PanelTriangulation {
  std::vector<Eigen::Vector2d> points;  // boundary first, in loop order, then interior
  std::vector<Eigen::Vector3i> triangles;
  std::vector<std::vector<int>> edge_points;  // per edge, indices into points
};

PanelTriangulation triangulate(const Panel& panel, const std::vector<int>& counts, const PanelMeshOptions& o) {
  PanelTriangulation out;
  const int edges = static_cast<int>(panel.edges.size());
  for (int e = 0; e < edges; ++e) {
    const auto samples = sample_edge_by_arc_length(panel, e, counts[e]);
    std::vector<int> ids;
    for (int k = 0; k < counts[e]; ++k) {
      ids.push_back(static_cast<int>(out.points.size()));
      out.points.push_back(samples[k]);
    }
    out.edge_points.push_back(ids);
  }
  const int boundary = static_cast<int>(out.points.size());
  for (int e = 0; e < edges; ++e) out.edge_points[e].push_back(out.edge_points[(e + 1) % edges].front());

  Cdt cdt;
  std::map<Cdt::Vertex_handle, int> index;
  std::vector<Cdt::Vertex_handle> handles;
  for (int i = 0; i < boundary; ++i) {
    auto vh = cdt.insert(Cdt::Point(out.points[i].x(), out.points[i].y()));
    if (index.count(vh)) throw PatternError("panel '" + panel.name + "': two boundary samples coincide");
    index[vh] = i;
    handles.push_back(vh);
  }
  try {
    for (int i = 0; i < boundary; ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % boundary]);
  } catch (const std::exception&) {
    throw PatternError("panel '" + panel.name + "': its sampled outline crosses itself and cannot be meshed");
  }
  // Boundary segments are never split: the stitches rely on their vertex counts.
  // The overload with seeds, given none (the same meshing): the one without
  // reads CGAL's seed mark before setting it (undefined behaviour, UBSan).
  const std::vector<Cdt::Point> no_seeds;
  CGAL::refine_Delaunay_mesh_2_without_edge_refinement(cdt, no_seeds.begin(), no_seeds.end(),
                                                       Criteria(o.aspect_bound, o.edge_cm * o.max_edge_ratio), false);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (index.count(v)) continue;
    index[v] = static_cast<int>(out.points.size());
    out.points.emplace_back(v->point().x(), v->point().y());
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain())
      out.triangles.emplace_back(index.at(f->vertex(0)), index.at(f->vertex(1)), index.at(f->vertex(2)));
  return out;
}

}  // namespace

std::vector<std::string> GarmentMesh::segmentation() const {
  std::vector<std::string> labels;
  labels.reserve(vertex_panel.size());
  for (int p : vertex_panel) labels.push_back(panel_names[p]);
  return labels;
}

std::vector<std::vector<int>> edge_segment_counts(const Pattern& pattern, double edge_cm) {
  if (!(edge_cm > 0)) throw std::invalid_argument("edge_segment_counts: edge_cm must be positive");
  std::vector<std::vector<double>> lengths;
  std::vector<std::vector<int>> counts;
  for (const auto& p : pattern.panels) {
    lengths.emplace_back();
    counts.emplace_back();
    for (int e = 0; e < static_cast<int>(p.edges.size()); ++e) {
      lengths.back().push_back(edge_length(p, e));
      counts.back().push_back(std::max(1, static_cast<int>(std::lround(lengths.back().back() / edge_cm))));
    }
  }
  for (const auto& s : pattern.stitches) {
    const int a = index_of_panel(pattern, s.a.panel), b = index_of_panel(pattern, s.b.panel);
    const double longer = std::max(lengths.at(a).at(s.a.edge), lengths.at(b).at(s.b.edge));
    const int n = std::max(1, static_cast<int>(std::lround(longer / edge_cm)));
    counts[a][s.a.edge] = counts[b][s.b.edge] = n;
  }
  return counts;
}

bool stitch_runs_reversed(const Pattern& pattern, const Stitch& stitch) {
  const Panel& a = pattern.panels[index_of_panel(pattern, stitch.a.panel)];
  const Panel& b = pattern.panels[index_of_panel(pattern, stitch.b.panel)];
  return facing(a) == facing(b);
}

std::vector<Eigen::Vector2d> sample_edge_by_arc_length(const Panel& panel, int edge, int count) {
  if (count < 1) throw std::invalid_argument("sample_edge_by_arc_length: count must be at least 1");
  constexpr int kTable = 2048;
  const auto dense = sample_edge(panel, edge, kTable + 1);
  std::vector<double> arc(kTable + 1, 0.0);
  for (int i = 1; i <= kTable; ++i) arc[i] = arc[i - 1] + (dense[i] - dense[i - 1]).norm();
  std::vector<Eigen::Vector2d> out{dense.front()};
  for (int k = 1; k < count; ++k) {
    const double s = arc.back() * k / count;
    const int i = static_cast<int>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
    const double f = (s - arc[i - 1]) / (arc[i] - arc[i - 1]);
    // Refine the parameter on the curve itself rather than on the chord polygon.
    out.push_back(edge_point(panel, edge, (i - 1 + f) / kTable));
  }
  out.push_back(dense.back());
  return out;
}

GarmentMesh mesh_pattern(const Pattern& pattern, const PanelMeshOptions& options) {
  GarmentMesh mesh;
  const auto counts = edge_segment_counts(pattern, options.edge_cm);
  for (std::size_t p = 0; p < pattern.panels.size(); ++p) {
    const Panel& panel = pattern.panels[p];
    const PanelTriangulation t = triangulate(panel, counts[p], options);
    const int offset = static_cast<int>(mesh.vertices.size());
    mesh.panel_names.push_back(panel.name);
    for (const auto& q : t.points) {
      mesh.rest.push_back(q);
      mesh.vertices.push_back(to_world(panel, q));
      mesh.vertex_panel.push_back(static_cast<int>(p));
    }
    for (const auto& tri : t.triangles) mesh.triangles.push_back(tri + Eigen::Vector3i::Constant(offset));
    mesh.edge_vertices.emplace_back();
    for (const auto& ids : t.edge_points) {
      mesh.edge_vertices.back().emplace_back();
      for (int id : ids) mesh.edge_vertices.back().back().push_back(id + offset);
    }
  }
  for (std::size_t k = 0; k < pattern.stitches.size(); ++k) {
    const Stitch& s = pattern.stitches[k];
    const auto& va = mesh.edge_vertices[index_of_panel(pattern, s.a.panel)][s.a.edge];
    const auto& vb = mesh.edge_vertices[index_of_panel(pattern, s.b.panel)][s.b.edge];
    const bool reversed = options.panels_face_outward || stitch_runs_reversed(pattern, s);
    const std::size_t n = va.size();
    for (std::size_t i = 0; i < n; ++i) {
      mesh.stitch_pairs.emplace_back(va[i], reversed ? vb[n - 1 - i] : vb[i]);
      mesh.pair_stitch.push_back(static_cast<int>(k));
    }
    mesh.stitch_labels.push_back("stitch " + std::to_string(k) + ": " + s.a.panel + " edge " +
                                 std::to_string(s.a.edge) + " to " + s.b.panel + " edge " + std::to_string(s.b.edge));
  }
  return mesh;
}

ClothMesh cloth_mesh(const GarmentMesh& mesh) {
  ClothMesh cloth;
  const Eigen::Index n = Eigen::Index(mesh.vertices.size());
  cloth.positions.resize(n, 3);
  cloth.rest_positions.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    cloth.positions.row(i) = mesh.vertices[size_t(i)].transpose();
    cloth.rest_positions.row(i) << mesh.rest[size_t(i)].x(), mesh.rest[size_t(i)].y(), 0.0;
  }
  cloth.faces.resize(Eigen::Index(mesh.triangles.size()), 3);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) cloth.faces.row(Eigen::Index(t)) = mesh.triangles[t].transpose();
  for (const auto& [a, b] : mesh.stitch_pairs) cloth.stitches.push_back({a, b});
  for (int k : mesh.pair_stitch) cloth.stitch_labels.push_back(mesh.stitch_labels.at(static_cast<std::size_t>(k)));
  return cloth;
}

}  // namespace nt::synth
