// SPDX-License-Identifier: BSD-3-Clause
#include "garment/validate.hpp"

#include "garment/errors.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <utility>

namespace nt {
namespace {

std::string panel_location(const Panel& panel) { return "pattern.panels." + panel.name; }

std::string edge_location(const Panel& panel, std::size_t edge) {
  return panel_location(panel) + ".edges[" + std::to_string(edge) + "]";
}

std::string stitch_location(std::size_t stitch, int side) {
  return "pattern.stitches[" + std::to_string(stitch) + "][" + std::to_string(side) + "]";
}

template <typename Derived>
bool finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

// A garment is a few metres at most; a pattern with a coordinate a kilometre
// away is corrupt, and such numbers overflow the simulator's arithmetic.
constexpr double kMaxCoordinateCm = 1e5;

// "not a finite number", "1e+200 cm is out of range ...", or "" when fine.
template <typename Derived>
std::string coordinate_problem(const Eigen::MatrixBase<Derived>& m) {
  if (!finite(m)) return "not a finite number";
  const double largest = m.cwiseAbs().maxCoeff();
  if (largest <= kMaxCoordinateCm) return "";
  char text[96];
  std::snprintf(text, sizeof text, "%g cm is out of range (at most %g cm from the origin)", largest, kMaxCoordinateCm);
  return text;
}

void check_edges(const Panel& panel, std::vector<std::string>& problems) {
  const int vertex_count = static_cast<int>(panel.vertices.size());
  bool any_curved = false, indices_ok = true;
  for (std::size_t i = 0; i < panel.edges.size(); ++i) {
    const Edge& e = panel.edges[i];
    any_curved = any_curved || e.curved;
    for (int v : {e.start, e.end}) {
      if (v < 0 || v >= vertex_count) {
        problems.push_back(edge_location(panel, i) + ".endpoints: vertex " + std::to_string(v) +
                           " does not exist (panel has " + std::to_string(vertex_count) + " vertices)");
        indices_ok = false;
      }
    }
    if (e.curved && !finite(e.curvature))
      problems.push_back(edge_location(panel, i) + ".curvature: not a finite number");
  }
  const std::size_t needed = any_curved ? 2 : 3;
  if (panel.edges.size() < needed)
    problems.push_back(panel_location(panel) + ".edges: " + std::to_string(panel.edges.size()) +
                       " edges cannot enclose an area (need at least " + std::to_string(needed) +
                       (any_curved ? ", one of them curved)" : " straight edges, or 2 with a curve)"));
  if (!indices_ok) return;

  for (std::size_t i = 0; i < panel.edges.size(); ++i) {
    const Edge& e = panel.edges[i];
    if (e.start == e.end)
      problems.push_back(edge_location(panel, i) + ".endpoints: starts and ends at vertex " + std::to_string(e.start));
    else if (panel.vertices[e.start] == panel.vertices[e.end])
      problems.push_back(edge_location(panel, i) + ": has zero length (vertices " + std::to_string(e.start) + " and " +
                         std::to_string(e.end) + " are at the same position)");
    const std::size_t next = (i + 1) % panel.edges.size();
    if (panel.edges[next].start != e.end)
      problems.push_back(edge_location(panel, next) + ": starts at vertex " + std::to_string(panel.edges[next].start) +
                         ", but edges[" + std::to_string(i) + "] ends at vertex " + std::to_string(e.end) +
                         " (the loop is not closed)");
  }
}

void check_panels(const Pattern& pattern, std::vector<std::string>& problems) {
  std::set<std::string> names;
  std::map<std::string, std::string> panel_of_class;
  for (const Panel& panel : pattern.panels) {
    if (panel.name.empty()) problems.push_back("pattern.panels: a panel has an empty name");
    if (!names.insert(panel.name).second) problems.push_back(panel_location(panel) + ": two panels have this name");
    if (panel.vertices.empty()) problems.push_back(panel_location(panel) + ".vertices: panel has no vertices");
    for (std::size_t v = 0; v < panel.vertices.size(); ++v)
      if (const std::string why = coordinate_problem(panel.vertices[v]); !why.empty())
        problems.push_back(panel_location(panel) + ".vertices[" + std::to_string(v) + "]: " + why);
    if (const std::string why = coordinate_problem(panel.translation); !why.empty())
      problems.push_back(panel_location(panel) + ".translation: " + why);
    if (!finite(panel.rotation_deg)) problems.push_back(panel_location(panel) + ".rotation: not a finite number");
    if (!panel.panel_class.empty()) {
      const auto [it, fresh] = panel_of_class.emplace(panel.panel_class, panel.name);
      if (!fresh)
        problems.push_back(panel_location(panel) + ".panel_class: class '" + panel.panel_class +
                           "' is already the class of panel '" + it->second + "' (one panel per class)");
    }
    check_edges(panel, problems);
  }
}

void check_stitches(const Pattern& pattern, std::vector<std::string>& problems) {
  std::map<std::pair<std::string, int>, std::size_t> stitch_of_edge;
  for (std::size_t s = 0; s < pattern.stitches.size(); ++s) {
    const Stitch& stitch = pattern.stitches[s];
    bool sides_ok = true;
    for (int side = 0; side < 2; ++side) {
      const EdgeRef& ref = side == 0 ? stitch.a : stitch.b;
      const Panel* panel = pattern.find(ref.panel);
      if (panel == nullptr) {
        problems.push_back(stitch_location(s, side) + ".panel: no panel named '" + ref.panel + "'");
        sides_ok = false;
      } else if (ref.edge < 0 || ref.edge >= static_cast<int>(panel->edges.size())) {
        problems.push_back(stitch_location(s, side) + ".edge: panel '" + ref.panel + "' has no edge " +
                           std::to_string(ref.edge) + " (it has " + std::to_string(panel->edges.size()) + " edges)");
        sides_ok = false;
      }
    }
    if (!sides_ok) continue;
    if (stitch.a == stitch.b) {
      problems.push_back("pattern.stitches[" + std::to_string(s) + "]: stitches edge " + std::to_string(stitch.a.edge) +
                         " of panel '" + stitch.a.panel + "' to itself");
      continue;
    }
    for (const EdgeRef* ref : {&stitch.a, &stitch.b}) {
      const auto [it, fresh] = stitch_of_edge.emplace(std::make_pair(ref->panel, ref->edge), s);
      if (!fresh)
        problems.push_back("pattern.stitches[" + std::to_string(s) + "]: edge " + std::to_string(ref->edge) +
                           " of panel '" + ref->panel + "' is already in pattern.stitches[" +
                           std::to_string(it->second) + "] (an edge joins at most one stitch)");
    }
  }
}

void check_panel_order(const Pattern& pattern, std::vector<std::string>& problems) {
  if (pattern.panel_order.empty()) return;
  std::set<std::string> listed;
  for (std::size_t i = 0; i < pattern.panel_order.size(); ++i) {
    const std::string& name = pattern.panel_order[i];
    const std::string where = "pattern.panel_order[" + std::to_string(i) + "]";
    if (pattern.find(name) == nullptr) problems.push_back(where + ": no panel named '" + name + "'");
    if (!listed.insert(name).second) problems.push_back(where + ": '" + name + "' is listed twice");
  }
  for (const Panel& panel : pattern.panels)
    if (listed.count(panel.name) == 0)
      problems.push_back("pattern.panel_order: does not list panel '" + panel.name + "'");
}

}  // namespace

std::vector<std::string> validation_problems(const Pattern& pattern) {
  std::vector<std::string> problems;
  if (pattern.panels.empty()) problems.push_back("pattern.panels: the pattern has no panels");
  check_panels(pattern, problems);
  check_stitches(pattern, problems);
  check_panel_order(pattern, problems);
  return problems;
}

void validate(const Pattern& pattern, const std::string& source) {
  const std::vector<std::string> problems = validation_problems(pattern);
  if (problems.empty()) return;
  if (problems.size() == 1) throw PatternError(source + ": " + problems.front());
  std::string message = source + ": " + std::to_string(problems.size()) + " problems:";
  for (const std::string& problem : problems) message += "\n  " + problem;
  throw PatternError(message);
}

}  // namespace nt
