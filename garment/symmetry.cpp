// SPDX-License-Identifier: BSD-3-Clause
#include "garment/symmetry.hpp"

#include "garment/edge_loops.hpp"
#include "garment/geometry.hpp"
#include "garment/placement.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace nt {
namespace {

const Eigen::Matrix3d kMirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();

const std::string& class_of(const Panel& p) { return p.panel_class.empty() ? p.name : p.panel_class; }

// A straight edge behaves as a curve with its control point at the midpoint.
Eigen::Vector2d effective_curvature(const Edge& e) { return e.curved ? e.curvature : Eigen::Vector2d(0.5, 0); }

// Loop vertices relative to the first one, in loop order.
std::vector<Eigen::Vector2d> relative_loop(const Panel& p) {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d first = p.vertices[size_t(p.edges[0].start)];
  for (const Edge& e : p.edges) out.push_back(p.vertices[size_t(e.start)] - first);
  return out;
}

Eigen::Vector3d centre(const Panel& p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Edge& e : p.edges) sum += to_world(p, p.vertices[size_t(e.start)]);
  return sum / double(p.edges.size());
}

double mean_distance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double d = 0;
  for (size_t k = 0; k < a.size(); ++k) d += (a[k] - b[k]).norm();
  return d / double(a.size());
}

bool usable(const Panel& p) {
  if (p.edges.size() < 3) return false;
  for (const Edge& e : p.edges)
    if (e.start < 0 || e.end < 0 || size_t(e.start) >= p.vertices.size() || size_t(e.end) >= p.vertices.size())
      return false;
  return true;
}

// Sets `target`'s loop (in loop order) to `shape` relative to its first vertex;
// `flip` mirrors the shape back (x -> -x) for a panel that was compared mirrored.
void set_loop(Panel& target, const std::vector<int>& loop_vertices, const std::vector<Eigen::Vector2d>& shape,
              bool flip) {
  const Eigen::Vector2d first = target.vertices[size_t(loop_vertices[0])];
  for (size_t k = 0; k < shape.size(); ++k) {
    const Eigen::Vector2d d = flip ? Eigen::Vector2d(-shape[k].x(), shape[k].y()) : shape[k];
    target.vertices[size_t(loop_vertices[k])] = first + d;
  }
}

std::vector<int> loop_vertices(const Panel& p) {
  std::vector<int> v;
  for (const Edge& e : p.edges) v.push_back(e.start);
  return v;
}

// Mirror-average two panels whose shapes correspond loop position by loop
// position: `b_mirrored` is mirrored(b), with edge_map taking b's edges to it.
void average_pair(Panel& a, Panel& b, const Panel& b_mirrored, const std::vector<int>& edge_map) {
  const auto ra = relative_loop(a), rb = relative_loop(b_mirrored);
  std::vector<Eigen::Vector2d> mean(ra.size());
  for (size_t k = 0; k < ra.size(); ++k) mean[k] = 0.5 * (ra[k] + rb[k]);
  std::vector<Eigen::Vector2d> curvature(ra.size());
  std::vector<bool> curved(ra.size());
  for (size_t k = 0; k < ra.size(); ++k) {
    curvature[k] = 0.5 * (effective_curvature(a.edges[k]) + effective_curvature(b_mirrored.edges[k]));
    curved[k] = a.edges[k].curved || b_mirrored.edges[k].curved;
  }
  set_loop(a, loop_vertices(a), mean, false);
  set_loop(b, loop_vertices(b_mirrored), mean, true);
  for (size_t k = 0; k < ra.size(); ++k) {
    a.edges[k].curved = curved[k];
    a.edges[k].curvature = curved[k] ? curvature[k] : Eigen::Vector2d::Zero();
  }
  // Mirroring and reversing an edge turns (cx, cy) into (1 - cx, cy), both ways.
  for (size_t j = 0; j < b.edges.size(); ++j) {
    const size_t k = size_t(edge_map[j]);
    b.edges[j].curved = curved[k];
    b.edges[j].curvature =
        curved[k] ? Eigen::Vector2d(1 - curvature[k].x(), curvature[k].y()) : Eigen::Vector2d::Zero();
  }
}

// Mirror-average where two panels of a pair sit: `a`'s rotation becomes the
// mean (as quaternions) of its own and that of `b` mirrored, its centre the
// mean of its own and `b`'s mirrored; `b` takes the mirror image of both.
// Each keeps its shape, so call it after average_pair.
void average_placement(Panel& a, Panel& b) {
  Eigen::Quaterniond qa = quaternion_from_rotation(panel_rotation(a));
  Eigen::Quaterniond qb = quaternion_from_rotation(kMirror * panel_rotation(b) * kMirror);
  if (qa.dot(qb) < 0) qb.coeffs() = -qb.coeffs();
  const Eigen::Quaterniond q = Eigen::Quaterniond(qa.coeffs() + qb.coeffs()).normalized();
  const Eigen::Vector3d c = 0.5 * (centre(a) + kMirror * centre(b));
  auto place = [](Panel& p, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& world_centre) {
    Eigen::Vector2d local = Eigen::Vector2d::Zero();
    for (const Edge& e : p.edges) local += p.vertices[size_t(e.start)];
    local /= double(p.edges.size());
    p.rotation_deg = euler_deg_from_rotation(rotation);
    p.translation = world_centre - panel_rotation(p) * Eigen::Vector3d(local.x(), local.y(), 0);
  };
  place(a, q.toRotationMatrix(), c);
  place(b, kMirror * q.toRotationMatrix() * kMirror, kMirror * c);
}

void scale_edge(Panel& p, int edge, double factor) {
  Eigen::Vector2d& s = p.vertices[size_t(p.edges[size_t(edge)].start)];
  Eigen::Vector2d& e = p.vertices[size_t(p.edges[size_t(edge)].end)];
  const Eigen::Vector2d mid = 0.5 * (s + e), half = 0.5 * (e - s) * factor;
  s = mid - half;
  e = mid + half;
}

}  // namespace

std::optional<EdgeRef> mirror_edge(const Pattern& pattern, const EdgeRef& edge, const SymmetryOptions& o) {
  const Panel* p = pattern.find(edge.panel);
  if (!p || !usable(*p) || edge.edge < 0 || size_t(edge.edge) >= p->edges.size()) return std::nullopt;
  // With the panel of the mirror class; a panel of a class that names no
  // side is its own mirror image, and so is top_front without a
  // top_front_left (a tee's whole front, not a jacket's half). A panel of a
  // sided class (sleeve_lf, ..._left) without its partner has none.
  const std::string partner = mirror_class(class_of(*p));
  const bool has_partner = !partner.empty() && std::any_of(pattern.panels.begin(), pattern.panels.end(),
                                                           [&](const Panel& q) { return class_of(q) == partner; });
  if (!has_partner && !partner.empty() && class_of(*p) != "top_front") return std::nullopt;
  if (!has_partner) {  // its own mirror image: edge j mirrors to the edge at map[j]
    std::vector<int> map;
    const Panel m = mirrored(*p, &map);
    if (mean_distance(relative_loop(*p), relative_loop(m)) > o.self_distance_cm) return std::nullopt;
    return EdgeRef{p->name, map[size_t(edge.edge)]};
  }
  for (const Panel& q : pattern.panels) {
    if (class_of(q) != partner || !usable(q) || q.edges.size() != p->edges.size()) continue;
    if ((centre(*p) - kMirror * centre(q)).norm() > o.pair_distance_cm) continue;
    // mirrored(q) follows p's loop: q's edge j lies where p's edge map[j] does.
    std::vector<int> map;
    const Panel m = mirrored(q, &map);
    if (mean_distance(relative_loop(*p), relative_loop(m)) > o.pair_distance_cm) continue;
    for (size_t j = 0; j < map.size(); ++j)
      if (map[j] == edge.edge) return EdgeRef{q.name, int(j)};
  }
  return std::nullopt;
}

std::string mirror_class(const std::string& c) {
  if (c == "top_front") return "top_front_left";
  if (c == "top_front_left") return "top_front";
  const std::pair<const char*, const char*> swaps[] = {{"_left", "_right"}, {"_right", "_left"}, {"_lf", "_rf"},
                                                       {"_rf", "_lf"},      {"_lb", "_rb"},      {"_rb", "_lb"}};
  for (const auto& [from, to] : swaps) {
    const std::string f(from);
    if (c.size() > f.size() && c.compare(c.size() - f.size(), f.size(), f) == 0)
      return c.substr(0, c.size() - f.size()) + to;
  }
  return "";
}

Panel mirrored(const Panel& panel, std::vector<int>* edge_map) {
  Panel m = panel;
  for (auto& v : m.vertices) v.x() = -v.x();
  for (auto& e : m.edges)
    if (e.curved) e.curvature.y() = -e.curvature.y();
  // p3 = R [x, y, 0] + T mirrored is (M R M) [-x, y, 0] + M T.
  m.rotation_deg = euler_deg_from_rotation(kMirror * panel_rotation(panel) * kMirror);
  m.translation = kMirror * panel.translation;
  std::vector<int> map = normalize_edge_loop(m);
  if (edge_map) *edge_map = std::move(map);
  return m;
}

std::string FrontHalves::describe() const {
  if (change == Change::none) return "";
  char text[96];
  std::snprintf(text, sizeof text, "top_front_left %s (the front %.2f of the back's width)",
                change == Change::added ? "added" : "dropped", ratio);
  return text;
}

FrontHalves settle_front_halves(Pattern& pattern, double split_ratio) {
  FrontHalves out;
  if (split_ratio <= 0) return out;
  auto find = [&](const std::string& cls) {
    return std::find_if(pattern.panels.begin(), pattern.panels.end(),
                        [&](const Panel& p) { return class_of(p) == cls; });
  };
  auto width = [](const Panel& p) {
    const auto [lo, hi] = panel_box(p);
    return hi.x() - lo.x();
  };
  const auto front = find("top_front"), back = find("top_back"), left = find("top_front_left");
  if (front == pattern.panels.end() || back == pattern.panels.end() || !usable(*front) || !usable(*back) ||
      width(*back) <= 0)
    return out;
  out.ratio = width(*front) / width(*back);
  auto& order = pattern.panel_order;
  if (out.ratio < split_ratio && left == pattern.panels.end()) {
    Panel half = mirrored(*front);
    half.name = half.panel_class = "top_front_left";
    const auto listed = std::find(order.begin(), order.end(), front->name);
    if (listed != order.end()) order.insert(listed + 1, half.name);
    pattern.panels.insert(front + 1, std::move(half));
    out.change = FrontHalves::Change::added;
  } else if (out.ratio >= split_ratio && left != pattern.panels.end()) {
    order.erase(std::remove(order.begin(), order.end(), left->name), order.end());
    pattern.panels.erase(left);
    out.change = FrontHalves::Change::dropped;
  }
  return out;
}

SymmetryReport symmetrize(Pattern& pattern, const SymmetryOptions& o) {
  SymmetryReport report;
  std::map<std::string, size_t> by_class;
  for (size_t i = 0; i < pattern.panels.size(); ++i)
    if (usable(pattern.panels[i])) by_class[class_of(pattern.panels[i])] = i;

  for (auto& [cls, i] : by_class) {
    Panel& a = pattern.panels[i];
    const std::string partner = mirror_class(cls);
    const auto it = partner.empty() ? by_class.end() : by_class.find(partner);
    if (it != by_class.end()) {
      if (!o.pairs || cls > partner) continue;  // each pair once
      Panel& b = pattern.panels[it->second];
      if (a.edges.size() != b.edges.size()) continue;
      if ((centre(a) - kMirror * centre(b)).norm() > o.pair_distance_cm) continue;
      std::vector<int> map;
      const Panel b_mirrored = mirrored(b, &map);
      average_pair(a, b, b_mirrored, map);
      if (o.placements) average_placement(a, b);
      report.pairs.emplace_back(a.name, b.name);
    } else if (o.self) {
      std::vector<int> map;
      const Panel m = mirrored(a, &map);
      if (mean_distance(relative_loop(a), relative_loop(m)) > o.self_distance_cm) continue;
      Panel copy = a;
      average_pair(a, copy, m, map);  // `a` becomes the mean of itself and its mirror image
      report.self.push_back(a.name);
    }
  }

  if (o.stitches) {
    auto key = [](const EdgeRef& e) { return std::make_pair(e.panel, e.edge); };
    std::set<std::pair<std::string, int>> used;
    for (const Stitch& s : pattern.stitches) used.insert(key(s.a)), used.insert(key(s.b));
    const std::vector<Stitch> existing = pattern.stitches;
    for (const Stitch& s : existing) {
      const auto a = mirror_edge(pattern, s.a, o), b = mirror_edge(pattern, s.b, o);
      if (!a || !b || a->panel == b->panel || used.count(key(*a)) || used.count(key(*b))) continue;
      used.insert(key(*a));
      used.insert(key(*b));
      pattern.stitches.push_back({*a, *b});
      report.stitches_added.push_back({*a, *b});
    }
  }

  if (o.stitch_lengths) {
    for (int pass = 0; pass < 5; ++pass) {
      for (const Stitch& s : pattern.stitches) {
        Panel* pa = pattern.find(s.a.panel);
        Panel* pb = pattern.find(s.b.panel);
        if (!pa || !pb || !usable(*pa) || !usable(*pb) || s.a.edge < 0 || s.b.edge < 0 ||
            size_t(s.a.edge) >= pa->edges.size() || size_t(s.b.edge) >= pb->edges.size())
          continue;
        const double la = edge_length(*pa, s.a.edge), lb = edge_length(*pb, s.b.edge);
        if (la <= 0 || lb <= 0) continue;
        const double target = 0.5 * (la + lb);
        const Panel before_a = *pa, before_b = *pb;
        scale_edge(*pa, s.a.edge, target / la);
        scale_edge(*pb, s.b.edge, target / lb);
        // Not where a panel's outline would cross itself (a strained seam
        // pulling a short side past its neighbour): it could not be cut.
        if ((outline_crosses_itself(*pa) && !outline_crosses_itself(before_a)) ||
            (outline_crosses_itself(*pb) && !outline_crosses_itself(before_b))) {
          *pa = before_a;
          *pb = before_b;
          continue;
        }
        if (pass == 0) ++report.stitches_equalized;
      }
    }
  }
  return report;
}

}  // namespace nt
