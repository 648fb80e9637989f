// SPDX-License-Identifier: BSD-3-Clause
#include "nn/stitch_model.hpp"

#include "garment/placement.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

namespace nt::nn {

EdgeFeature edge_feature(const Panel& panel, int edge) {
  const Edge& e = panel.edges.at(size_t(edge));
  const Eigen::Vector3d s = to_world(panel, panel.vertices.at(size_t(e.start)));
  const Eigen::Vector3d t = to_world(panel, panel.vertices.at(size_t(e.end)));
  EdgeFeature f;
  f << s, t, e.curved ? e.curvature.x() : 0.5, e.curved ? e.curvature.y() : 0.0;
  return f;
}

EdgeFeature flipped(const EdgeFeature& f) {
  EdgeFeature g;
  g << f.segment<3>(3), f.segment<3>(0), 1 - f[6], -f[7];
  return g;
}

std::vector<EdgePair> cross_panel_pairs(const Pattern& pattern) {
  std::vector<EdgePair> out;
  for (size_t p = 0; p < pattern.panels.size(); ++p)
    for (size_t q = p + 1; q < pattern.panels.size(); ++q)
      for (size_t i = 0; i < pattern.panels[p].edges.size(); ++i)
        for (size_t j = 0; j < pattern.panels[q].edges.size(); ++j)
          out.push_back({{pattern.panels[p].name, int(i)}, {pattern.panels[q].name, int(j)}});
  return out;
}

torch::Tensor pair_features(const Pattern& pattern, const std::vector<EdgePair>& pairs, const StitchModelInfo& info) {
  torch::Tensor out = torch::empty({long(pairs.size()), 16}, torch::kFloat64);
  auto acc = out.accessor<double, 2>();
  for (size_t k = 0; k < pairs.size(); ++k) {
    const EdgeFeature a = edge_feature(*pattern.find(pairs[k].a.panel), pairs[k].a.edge);
    const EdgeFeature b = edge_feature(*pattern.find(pairs[k].b.panel), pairs[k].b.edge);
    for (int d = 0; d < 8; ++d) {
      acc[long(k)][d] = (a[d] - info.feature_min[size_t(d)]) / info.feature_range[size_t(d)];
      acc[long(k)][d + 8] = (b[d] - info.feature_min[size_t(d + 8)]) / info.feature_range[size_t(d + 8)];
    }
  }
  return out.to(torch::kFloat32);
}

SeamKind seam_kind(const Pattern& pattern, const EdgeRef& a, const EdgeRef& b) {
  auto side = [&](const EdgeRef& r) {
    const Panel* p = pattern.find(r.panel);
    if (!p) throw std::invalid_argument("seam_kind: no panel '" + r.panel + "'");
    return std::make_tuple(p->panel_class.empty() ? p->name : p->panel_class, r.edge,
                           static_cast<int>(p->edges.size()));
  };
  auto x = side(a), y = side(b);
  if (y < x) std::swap(x, y);
  return {std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<0>(y), std::get<1>(y), std::get<2>(y)};
}

std::set<SeamKind> seam_kinds(const std::vector<Pattern>& patterns) {
  std::set<SeamKind> out;
  for (const Pattern& p : patterns)
    for (const Stitch& s : p.stitches) out.insert(seam_kind(p, s.a, s.b));
  return out;
}

std::vector<std::string> class_set(const Pattern& pattern) {
  std::set<std::string> names;
  for (const Panel& p : pattern.panels) names.insert(p.panel_class.empty() ? p.name : p.panel_class);
  return {names.begin(), names.end()};
}

std::map<std::vector<std::string>, std::set<SeamKind>> garment_seam_kinds(const std::vector<Pattern>& patterns) {
  std::map<std::vector<std::string>, std::set<SeamKind>> out;
  for (const Pattern& p : patterns) {
    std::set<SeamKind>& kinds = out[class_set(p)];
    for (const Stitch& s : p.stitches) kinds.insert(seam_kind(p, s.a, s.b));
  }
  return out;
}

std::vector<Stitch> predict_stitches(const StitchMlp& model, const StitchModelInfo& info, const Pattern& pattern,
                                     double threshold, std::vector<ScoredPair>* scores) {
  const std::vector<EdgePair> pairs = cross_panel_pairs(pattern);
  if (pairs.empty()) return {};
  torch::NoGradGuard no_grad;
  const torch::Tensor p =
      model.ptr()->probability(pair_features(pattern, pairs, info)).reshape({-1}).to(torch::kFloat64);
  auto acc = p.accessor<double, 1>();
  std::vector<ScoredPair> scored;
  for (size_t k = 0; k < pairs.size(); ++k) scored.push_back({pairs[k], acc[long(k)]});
  if (scores) *scores = scored;
  return select_stitches(pattern, info, std::move(scored), threshold);
}

std::vector<Stitch> select_stitches(const Pattern& pattern, const StitchModelInfo& info, std::vector<ScoredPair> scored,
                                    double threshold) {
  std::stable_sort(scored.begin(), scored.end(),
                   [](const ScoredPair& x, const ScoredPair& y) { return x.probability > y.probability; });
  // Two panel shapes the training garments sew together are sewn only as they
  // are there; two panels of classes they never sew together not at all; two
  // of those classes in shapes they never show together are left to the model.
  // A pattern with the panel classes of some training garments is sewn as
  // those garments are (a waistband dress's bodice to its waistband, not to
  // its skirt as a dress without one has it).
  const auto same_garments = info.garment_seams.find(class_set(pattern));
  const std::set<SeamKind>& seams = same_garments != info.garment_seams.end() ? same_garments->second : info.seams;
  using Shape = std::pair<std::string, int>;  // panel class, edge count
  std::set<std::pair<Shape, Shape>> shapes;
  std::set<std::pair<std::string, std::string>> classes;
  for (const SeamKind& k : seams) {
    shapes.insert({{k.class_a, k.edges_a}, {k.class_b, k.edges_b}});
    classes.insert({k.class_a, k.class_b});
  }
  auto refused = [&](const EdgePair& pair) {
    if (seams.empty()) return false;
    const SeamKind k = seam_kind(pattern, pair.a, pair.b);
    if (shapes.count({{k.class_a, k.edges_a}, {k.class_b, k.edges_b}})) return !seams.count(k);
    return !classes.count({k.class_a, k.class_b});
  };
  using EdgeKey = std::pair<std::string, int>;
  auto key = [](const EdgeRef& e) { return EdgeKey{e.panel, e.edge}; };
  std::set<EdgeKey> used;
  std::vector<Stitch> out;
  auto take = [&](const EdgePair& pair) {
    if (used.count(key(pair.a)) || used.count(key(pair.b)))
      return false;  // an edge joins one stitch: the most probable
    used.insert(key(pair.a));
    used.insert(key(pair.b));
    out.push_back({pair.a, pair.b});
    return true;
  };
  // The pairs above the threshold the kinds allow, most probable first, per edge.
  std::map<EdgeKey, std::vector<EdgeRef>> sure;
  for (const auto& s : scored) {
    if (s.probability <= threshold) break;
    if (refused(s.pair)) continue;
    take(s.pair);
    sure[key(s.pair.a)].push_back(s.pair.b);
    sure[key(s.pair.b)].push_back(s.pair.a);
  }
  // Two stitches for one: where a stitch (a, b) holds the edges that two other
  // sure pairs, (a, c) and (b, d) with c and d free, would sew, those two
  // replace it. Taken most probable first, a seam between two panels could cut
  // out the panel between them (a skirt's front sewn to its back past its
  // side panel, a bodice to a skirt past the waistband).
  auto give_way = [&](size_t k) {
    const EdgeRef a = out[k].a, b = out[k].b;
    for (const EdgeRef& c : sure[key(a)])
      for (const EdgeRef& d : sure[key(b)])
        if (!used.count(key(c)) && !used.count(key(d)) && key(c) != key(d)) {
          out[k] = {a, c};
          out.push_back({b, d});
          used.insert(key(c));
          used.insert(key(d));
          return true;
        }
    return false;
  };
  for (bool more = true; more;) {
    more = false;
    for (size_t k = 0; k < out.size() && !more; ++k) more = give_way(k);
  }
  std::map<std::string, std::string> piece;  // panel -> a panel of the same sewn piece (union-find)
  for (const Panel& panel : pattern.panels) piece[panel.name] = panel.name;
  std::function<std::string(const std::string&)> root = [&](const std::string& n) {
    return piece[n] == n ? n : piece[n] = root(piece[n]);
  };
  for (const Stitch& s : out) piece[root(s.a.panel)] = root(s.b.panel);
  auto join = [&](const EdgePair& pair) {
    if (!take(pair)) return false;
    piece[root(pair.a.panel)] = root(pair.b.panel);
    return true;
  };
  // A garment is one piece: while some panels are sewn to none of the others,
  // join them by the most probable free pair of edges between two pieces,
  // one the kinds of seam allow where there is one.
  for (bool allowed_only : {true, false})
    for (bool joined = true; joined;) {
      joined = false;
      for (const auto& s : scored)
        if (root(s.pair.a.panel) != root(s.pair.b.panel) && !(allowed_only && refused(s.pair)) && join(s.pair)) {
          joined = true;
          break;
        }
    }
  return out;
}

}  // namespace nt::nn
