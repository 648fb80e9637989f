// SPDX-License-Identifier: BSD-3-Clause
#include "nn/pattern_tensor.hpp"

#include "garment/errors.hpp"
#include "garment/placement.hpp"
#include "garment/symmetry.hpp"
#include "nn/standardization.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace nt::nn {
namespace {

int slot_of(const Panel& panel, const PanelClasses& classes, const std::string& where) {
  const std::string& key = panel.panel_class.empty() ? panel.name : panel.panel_class;
  const std::optional<int> slot = classes.index_of(key);
  if (!slot)
    throw PatternError(where + ": panel '" + panel.name + "' has no panel class ('" + key +
                       "' is neither a class nor an alias of the model's classes)");
  return *slot;
}

// Vertices along the loop from the origin; the last edge returns to vertex 0.
Panel panel_from_rows(const std::string& name, const std::vector<Eigen::Vector4d>& rows, bool close_with_edge,
                      double straight_tolerance) {
  Panel panel;
  panel.name = name;
  panel.panel_class = name;
  const int n = static_cast<int>(rows.size());
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  panel.vertices.push_back(at);
  const int with_vertex = close_with_edge ? n : n - 1;
  for (int i = 0; i < with_vertex; ++i) {
    at += rows[static_cast<std::size_t>(i)].head<2>();
    panel.vertices.push_back(at);
  }
  const int vertex_count = static_cast<int>(panel.vertices.size());
  for (int i = 0; i < n; ++i) {
    Edge e;
    e.start = i;
    e.end = (i + 1) % vertex_count;
    const Eigen::Vector2d c = rows[static_cast<std::size_t>(i)].tail<2>();
    // With a tolerance the control point's distance from the line decides; without
    // one (the exact inverse) anything but the midpoint (0.5, 0) is a curve.
    e.curved = std::abs(c.y()) > straight_tolerance || (straight_tolerance == 0 && c.x() != 0.5);
    if (e.curved) e.curvature = c;
    panel.edges.push_back(e);
  }
  if (close_with_edge) panel.edges.push_back({n, 0, false, Eigen::Vector2d::Zero()});
  return panel;
}

void place(Panel& panel, const Eigen::Matrix<double, 7, 1>& placement) {
  Eigen::Vector4d xyzw = placement.head<4>();
  if (!(xyzw.norm() > 1e-12)) xyzw = Eigen::Vector4d(0, 0, 0, 1);  // no direction: identity
  panel.rotation_deg = euler_deg_from_quaternion(quaternion_from_xyzw(xyzw));
  panel.translation = origin_translation_from_universal(panel, placement.tail<3>());
}

Eigen::Matrix<double, 7, 1> placement_row(const torch::Tensor& placement, int64_t slot) {
  const auto a = placement.accessor<double, 2>();
  Eigen::Matrix<double, 7, 1> row;
  for (int j = 0; j < 7; ++j) row[j] = a[slot][j];
  return row;
}

}  // namespace

PatternTensors pattern_to_tensors(const Pattern& pattern, const PanelClasses& classes, int64_t max_edges) {
  const int64_t p = classes.size();
  const std::string where = "pattern '" + pattern.name + "'";
  const auto f64 = torch::TensorOptions().dtype(torch::kFloat64);
  PatternTensors t;
  t.edges = torch::zeros({p, max_edges, 4}, f64);
  t.placement = torch::zeros({p, 7}, f64);
  t.edge_counts = torch::zeros({p}, torch::kInt64);
  auto edges = t.edges.accessor<double, 3>();
  auto placement = t.placement.accessor<double, 2>();
  auto counts = t.edge_counts.accessor<int64_t, 1>();
  std::map<std::string, int> slot_of_panel;
  for (const Panel& panel : pattern.panels) {
    const int slot = slot_of(panel, classes, where);
    if (counts[slot] > 0)
      throw PatternError(where + ": panels '" + panel.name + "' and another both have class '" + classes.name(slot) +
                         "' (a pattern holds at most one panel per class)");
    const int64_t n = static_cast<int64_t>(panel.edges.size());
    if (n == 0 || n > max_edges)
      throw PatternError(where + ": panel '" + panel.name + "' has " + std::to_string(n) +
                         " edges; the model takes 1 to " + std::to_string(max_edges));
    for (int64_t i = 0; i < n; ++i) {
      const Edge& e = panel.edges[static_cast<std::size_t>(i)];
      const Edge& next = panel.edges[static_cast<std::size_t>((i + 1) % n)];
      if (e.end != next.start)
        throw PatternError(where + ": panel '" + panel.name + "' edges[" + std::to_string(i) + "] ends at vertex " +
                           std::to_string(e.end) + " but the next edge starts at " + std::to_string(next.start) +
                           " (the loop is not closed)");
      const Eigen::Vector2d d =
          panel.vertices.at(static_cast<std::size_t>(e.end)) - panel.vertices.at(static_cast<std::size_t>(e.start));
      edges[slot][i][0] = d.x();
      edges[slot][i][1] = d.y();
      edges[slot][i][2] = e.curved ? e.curvature.x() : 0.5;  // a straight edge's control point is its midpoint
      edges[slot][i][3] = e.curved ? e.curvature.y() : 0.0;
    }
    counts[slot] = n;
    const Eigen::Vector4d q = quaternion_xyzw(quaternion_from_euler_deg(panel.rotation_deg));
    const Eigen::Vector3d u = universal_translation(panel);
    for (int j = 0; j < 4; ++j) placement[slot][j] = q[j];
    for (int j = 0; j < 3; ++j) placement[slot][4 + j] = u[j];
    slot_of_panel[panel.name] = slot;
  }
  t.stitches = torch::zeros({static_cast<int64_t>(pattern.stitches.size()), 4}, torch::kInt64);
  auto stitches = t.stitches.accessor<int64_t, 2>();
  for (std::size_t s = 0; s < pattern.stitches.size(); ++s) {
    const Stitch& st = pattern.stitches[s];
    int column = 0;
    for (const EdgeRef* ref : {&st.a, &st.b}) {
      const auto it = slot_of_panel.find(ref->panel);
      if (it == slot_of_panel.end())
        throw PatternError(where + ": stitches[" + std::to_string(s) + "] names panel '" + ref->panel +
                           "', which the pattern does not have");
      stitches[static_cast<int64_t>(s)][column++] = it->second;
      stitches[static_cast<int64_t>(s)][column++] = ref->edge;
    }
  }
  return t;
}

Pattern pattern_from_tensors(const PatternTensors& tensors, const PanelClasses& classes) {
  const torch::Tensor edges_t = tensors.edges.to(torch::kFloat64).contiguous();
  const torch::Tensor placement_t = tensors.placement.to(torch::kFloat64).contiguous();
  const auto edges = edges_t.accessor<double, 3>();
  const auto counts = tensors.edge_counts.accessor<int64_t, 1>();
  Pattern pattern;
  for (int64_t slot = 0; slot < counts.size(0); ++slot) {
    const int64_t n = counts[slot];
    if (n == 0) continue;
    std::vector<Eigen::Vector4d> rows;
    for (int64_t i = 0; i < n; ++i)
      rows.emplace_back(edges[slot][i][0], edges[slot][i][1], edges[slot][i][2], edges[slot][i][3]);
    Panel panel = panel_from_rows(classes.name(static_cast<int>(slot)), rows, false, 0.0);
    place(panel, placement_row(placement_t, slot));
    pattern.panels.push_back(std::move(panel));
  }
  if (tensors.stitches.defined()) {
    const auto s = tensors.stitches.accessor<int64_t, 2>();
    for (int64_t i = 0; i < s.size(0); ++i)
      pattern.stitches.push_back({{classes.name(static_cast<int>(s[i][0])), static_cast<int>(s[i][1])},
                                  {classes.name(static_cast<int>(s[i][2])), static_cast<int>(s[i][3])}});
  }
  return pattern;
}

PresenceGroups fit_presence_groups(const std::vector<PatternTensors>& patterns) {
  PresenceGroups out;
  if (patterns.empty()) return out;
  const int64_t p = patterns.front().edge_counts.size(0);
  std::vector<std::vector<bool>> present(static_cast<std::size_t>(p));  // per slot, per pattern
  for (const PatternTensors& t : patterns) {
    const auto counts = t.edge_counts.accessor<int64_t, 1>();
    for (int64_t s = 0; s < p; ++s) present[static_cast<std::size_t>(s)].push_back(counts[s] > 0);
  }
  std::vector<bool> taken(static_cast<std::size_t>(p), false);
  for (int64_t a = 0; a < p; ++a) {
    const auto& pa = present[static_cast<std::size_t>(a)];
    if (taken[static_cast<std::size_t>(a)] || std::find(pa.begin(), pa.end(), true) == pa.end()) continue;
    std::vector<int> group{static_cast<int>(a)};
    for (int64_t b = a + 1; b < p; ++b)
      if (!taken[static_cast<std::size_t>(b)] && present[static_cast<std::size_t>(b)] == pa) {
        group.push_back(static_cast<int>(b));
        taken[static_cast<std::size_t>(b)] = true;
      }
    if (group.size() > 1) out.groups.push_back(group);
  }
  return out;
}

std::vector<bool> present_slots(const torch::Tensor& presence_logits, const PresenceGroups& groups, double threshold) {
  const torch::Tensor p = torch::sigmoid(presence_logits.detach().to(torch::kFloat64).cpu()).contiguous();
  const auto a = p.accessor<double, 1>();
  std::vector<double> decided(static_cast<std::size_t>(a.size(0)));
  for (int64_t s = 0; s < a.size(0); ++s) decided[static_cast<std::size_t>(s)] = a[s];
  for (const auto& group : groups.groups) {
    double mean = 0;
    for (int s : group) mean += a[s];
    mean /= static_cast<double>(group.size());
    for (int s : group) decided[static_cast<std::size_t>(s)] = mean;
  }
  std::vector<bool> out(decided.size());
  for (size_t s = 0; s < decided.size(); ++s) out[s] = decided[s] > threshold;
  return out;
}

PredictedPattern pattern_from_prediction(const GarmentOutput& output, const Standardization& stats,
                                         const PanelClasses& classes, const PresenceGroups& groups,
                                         const PredictionReading& reading) {
  const torch::Tensor standardized = output.edges.detach().narrow(-1, 0, 4).to(torch::kFloat64).cpu();
  const torch::Tensor raw = stats.unstandardize_edges(standardized).contiguous();
  const torch::Tensor place_raw =
      stats.unstandardize_placement(output.placement.detach().to(torch::kFloat64).cpu()).contiguous();
  const torch::Tensor row_p = torch::sigmoid(output.rows.detach().to(torch::kFloat64).cpu()).contiguous();
  const auto rows_a = raw.accessor<double, 3>();
  const auto row_pa = row_p.accessor<double, 2>();
  const int64_t slots = rows_a.size(0), max_rows = rows_a.size(1);

  const std::vector<bool> present = present_slots(output.presence, groups, reading.presence_threshold);
  PredictedPattern out;
  for (int64_t slot = 0; slot < slots; ++slot) {
    if (!present[static_cast<std::size_t>(slot)]) continue;
    int64_t n = 0;
    while (n < max_rows && row_pa[slot][n] > reading.row_threshold) ++n;
    n = std::min<int64_t>(max_rows, std::max<int64_t>(n, reading.min_edges));
    std::vector<Eigen::Vector4d> rows;
    for (int64_t i = 0; i < n; ++i)
      rows.emplace_back(rows_a[slot][i][0], rows_a[slot][i][1], rows_a[slot][i][2], rows_a[slot][i][3]);
    Eigen::Vector2d end = Eigen::Vector2d::Zero();
    for (const Eigen::Vector4d& r : rows) end += r.head<2>();
    const bool open = end.norm() > reading.closure_tolerance_cm;
    const std::string& name = classes.name(static_cast<int>(slot));
    Panel panel = panel_from_rows(name, rows, open, reading.straight_tolerance);
    place(panel, placement_row(place_raw, slot));
    if (open) out.open_loops.push_back(name);
    out.pattern.panels.push_back(std::move(panel));
  }
  // The front halves, where the classes have them; a half added as the
  // mirror image of an open front is open too, a dropped one no longer is.
  if (classes.index_of("top_front_left")) {
    const FrontHalves halves = settle_front_halves(out.pattern, reading.front_split_ratio);
    auto& open = out.open_loops;
    const bool front_open = std::find(open.begin(), open.end(), "top_front") != open.end();
    if (halves.change == FrontHalves::Change::added && front_open) open.push_back("top_front_left");
    if (halves.change == FrontHalves::Change::dropped)
      open.erase(std::remove(open.begin(), open.end(), "top_front_left"), open.end());
    out.front_halves = halves.describe();
  }
  return out;
}

}  // namespace nt::nn
