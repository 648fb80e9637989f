// SPDX-License-Identifier: BSD-3-Clause
#include "nn/stitch_model.hpp"

#include "garment/geometry.hpp"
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

namespace {

std::string class_of(const Panel& p) { return p.panel_class.empty() ? p.name : p.panel_class; }

// What the kinds of seam allow. Two panel shapes the training garments sew
// together are sewn only as they are there; two panels of classes they never
// sew together not at all; two of those classes in shapes they never show
// together are left to the model. A pattern with the panel classes of some
// training garments is sewn as those garments are (a waistband dress's bodice
// to its waistband, not to its skirt as a dress without one has it).
struct SeamRules {
  using Shape = std::pair<std::string, int>;  // panel class, edge count
  const std::set<SeamKind>* seams = nullptr;
  bool same_garments = false;  // some training garments have the pattern's panel classes
  std::set<std::pair<Shape, Shape>> shapes;
  std::set<std::pair<std::string, std::string>> classes;

  SeamRules(const Pattern& pattern, const StitchModelInfo& info) {
    same_garments = info.garment_seams.find(class_set(pattern)) != info.garment_seams.end();
    seams = same_garments ? &info.garment_seams.at(class_set(pattern)) : &info.seams;
    for (const SeamKind& k : *seams) {
      shapes.insert({{k.class_a, k.edges_a}, {k.class_b, k.edges_b}});
      classes.insert({k.class_a, k.class_b});
    }
  }
  bool refused(const Pattern& pattern, const EdgePair& pair) const {
    if (seams->empty()) return false;
    const SeamKind k = seam_kind(pattern, pair.a, pair.b);
    if (shapes.count({{k.class_a, k.edges_a}, {k.class_b, k.edges_b}})) return !seams->count(k);
    return !classes.count({k.class_a, k.class_b});
  }
  // Some training garment sews a panel of shape a to one of shape b.
  bool sewn(const Shape& a, const Shape& b) const { return shapes.count({a, b}) || shapes.count({b, a}); }
};

}  // namespace

std::vector<Stitch> select_stitches(const Pattern& pattern, const StitchModelInfo& info, std::vector<ScoredPair> scored,
                                    double threshold) {
  std::stable_sort(scored.begin(), scored.end(),
                   [](const ScoredPair& x, const ScoredPair& y) { return x.probability > y.probability; });
  const SeamRules rules(pattern, info);
  auto refused = [&](const EdgePair& pair) { return rules.refused(pattern, pair); };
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

namespace {

// Where training garments sew a panel's class to other classes of a pattern
// no training garment has the classes of, in shapes with one edge more than
// the panel has: those classes. Where the panel's own shape is never sewn to
// some of them, those only; where it is sewn to all (a tee's back and a
// sleeveless jumpsuit's both have 8 edges, but only the latter's edges 0 and 1
// are its waist), all, and `shape_known`.
struct SplitQuestion {
  std::set<std::string> partners;
  bool shape_known = false;
};

SplitQuestion split_question(const Pattern& pattern, const Panel& panel, const SeamRules& rules) {
  SplitQuestion unknown, known;
  known.shape_known = true;
  if (rules.same_garments) return unknown;
  const std::string c = class_of(panel);
  const int n = static_cast<int>(panel.edges.size());
  for (const Panel& other : pattern.panels) {
    const std::string d = class_of(other);
    const SeamRules::Shape o{d, static_cast<int>(other.edges.size())};
    if (d == c || !rules.sewn({c, n + 1}, o)) continue;
    (rules.sewn({c, n}, o) ? known : unknown).partners.insert(d);
  }
  return unknown.partners.empty() ? known : unknown;
}

// The kinds of seam of `info` for a panel of class c whose edge `split` of n
// is split in two. With each shape of a class other than the `partners`
// (whose seams with c's n + 1 edges decide the halves) that the n-edge shape
// is sewn to, the panel is sewn as the n-edge shape is: the edges after the
// split numbered one higher, the split edge's own seams left out, and the
// n + 1 shape's seams with it dropped (another garment's, whose extra edge
// lies elsewhere). A tee's back split at its hem is sewn to its sleeves as a
// tee's back is, not as a 9-edge back with its neck in two halves.
StitchModelInfo carried_over(const StitchModelInfo& info, const std::set<std::string>& partners, const std::string& c,
                             int n, int split) {
  StitchModelInfo out = info;
  std::set<SeamRules::Shape> carried;  // the shapes whose seams with the n-edge shape are carried over
  std::vector<SeamKind> added;
  for (const SeamKind& k : info.seams) {
    const bool a = k.class_a == c && k.edges_a == n, b = k.class_b == c && k.edges_b == n;
    if (a == b) continue;  // not this shape, or a seam within the class
    const SeamRules::Shape other = a ? SeamRules::Shape{k.class_b, k.edges_b} : SeamRules::Shape{k.class_a, k.edges_a};
    if (partners.count(other.first)) continue;
    carried.insert(other);
    const int edge = a ? k.edge_a : k.edge_b;
    if (edge == split) continue;
    auto x = std::make_tuple(c, edge < split ? edge : edge + 1, n + 1);
    auto y = std::make_tuple(other.first, a ? k.edge_b : k.edge_a, other.second);
    if (y < x) std::swap(x, y);
    added.push_back({std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<0>(y), std::get<1>(y), std::get<2>(y)});
  }
  for (auto it = out.seams.begin(); it != out.seams.end();) {
    const bool a = it->class_a == c && it->edges_a == n + 1, b = it->class_b == c && it->edges_b == n + 1;
    const SeamRules::Shape other =
        a ? SeamRules::Shape{it->class_b, it->edges_b} : SeamRules::Shape{it->class_a, it->edges_a};
    it = a != b && carried.count(other) ? out.seams.erase(it) : std::next(it);
  }
  out.seams.insert(added.begin(), added.end());
  return out;
}

double probability_of(const std::vector<ScoredPair>& scores, const Stitch& st) {
  for (const ScoredPair& sp : scores)
    if ((sp.pair.a == st.a && sp.pair.b == st.b) || (sp.pair.a == st.b && sp.pair.b == st.a)) return sp.probability;
  return 0;
}

}  // namespace

std::vector<Stitch> predict_stitches_splitting(const StitchMlp& model, const StitchModelInfo& info, Pattern& pattern,
                                               double threshold, std::vector<EdgeRef>* splits) {
  std::vector<ScoredPair> scores;
  std::vector<Stitch> stitches = predict_stitches(model, info, pattern, threshold, &scores);
  const SeamRules rules(pattern, info);  // a split changes no panel's class
  StitchModelInfo current = info;        // with the kinds the splits so far carry over
  for (size_t i = 0; i < pattern.panels.size(); ++i) {
    const SplitQuestion question = split_question(pattern, pattern.panels[i], rules);
    if (question.partners.empty()) continue;
    const std::string panel = pattern.panels[i].name;
    // The stitches of the panel's edges `first` and `first + 1` to panels of
    // those classes: their probabilities summed, how many are sewn as a
    // training garment sews them, and to which panels.
    struct Sewn {
      double probability = 0;
      int known = 0;
      std::set<std::string> to;
    };
    auto sewn = [&](const Pattern& p, const std::vector<Stitch>& found, const std::vector<ScoredPair>& s, int first) {
      Sewn out;
      for (const Stitch& st : found)
        for (const auto& [mine, theirs] : {std::pair{st.a, st.b}, std::pair{st.b, st.a}}) {
          if (mine.panel != panel || (mine.edge != first && mine.edge != first + 1)) continue;
          if (!question.partners.count(class_of(*p.find(theirs.panel)))) continue;
          out.probability += probability_of(s, st);
          out.known += rules.seams->count(seam_kind(p, st.a, st.b)) ? 1 : 0;
          out.to.insert(theirs.panel);
        }
      return out;
    };
    // A split counts where both halves are sewn to panels of those classes,
    // each as a training garment sews them; of those, the most probable pair.
    // Where the panel's shape is one training garments sew to those classes
    // too, the pair must also be more probable than the panel's stitches to
    // the same panels without the split.
    int chosen = -1;
    double best = 0;
    Pattern chosen_pattern;
    std::vector<Stitch> chosen_stitches;
    std::vector<ScoredPair> chosen_scores;
    StitchModelInfo chosen_info;
    for (int e = 0; e < static_cast<int>(pattern.panels[i].edges.size()); ++e) {
      Pattern candidate = pattern;
      split_edge(candidate.panels[i], e);
      // First with every class in question kept to the n + 1 shape's seams;
      // then with only those the halves are sewn to, the panel's other seams
      // as its n-edge shape's.
      const int n = static_cast<int>(pattern.panels[i].edges.size());
      StitchModelInfo carried = carried_over(current, question.partners, class_of(pattern.panels[i]), n, e);
      std::vector<ScoredPair> candidate_scores;
      std::vector<Stitch> found = predict_stitches(model, carried, candidate, threshold, &candidate_scores);
      Sewn halves = sewn(candidate, found, candidate_scores, e);
      std::set<std::string> sewn_to;
      for (const std::string& name : halves.to) sewn_to.insert(class_of(*candidate.find(name)));
      if (halves.known == 2 && sewn_to != question.partners) {
        carried = carried_over(current, sewn_to, class_of(pattern.panels[i]), n, e);
        found = predict_stitches(model, carried, candidate, threshold, &candidate_scores);
        halves = sewn(candidate, found, candidate_scores, e);
      }
      if (halves.known != 2 || halves.probability <= best) continue;
      if (question.shape_known) {
        double before = 0;
        for (const Stitch& st : stitches)
          if ((st.a.panel == panel && halves.to.count(st.b.panel)) || (st.b.panel == panel && halves.to.count(st.a.panel)))
            before += probability_of(scores, st);
        if (halves.probability <= before) continue;
      }
      best = halves.probability;
      chosen = e;
      chosen_pattern = std::move(candidate);
      chosen_stitches = std::move(found);
      chosen_scores = std::move(candidate_scores);
      chosen_info = std::move(carried);
    }
    if (chosen < 0) continue;
    if (splits) splits->push_back({panel, chosen});
    pattern = std::move(chosen_pattern);
    stitches = std::move(chosen_stitches);
    scores = std::move(chosen_scores);
    current = std::move(chosen_info);
  }
  return stitches;
}

}  // namespace nt::nn
