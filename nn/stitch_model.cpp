// SPDX-License-Identifier: BSD-3-Clause
#include "nn/stitch_model.hpp"

#include "garment/geometry.hpp"
#include "garment/placement.hpp"

#include <algorithm>
#include <cmath>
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

double edge_distance(const EdgeFeature& a, const EdgeFeature& b) {
  const double same = (a.head<3>() - b.head<3>()).norm() + (a.segment<3>(3) - b.segment<3>(3)).norm();
  const double crossed = (a.head<3>() - b.segment<3>(3)).norm() + (a.segment<3>(3) - b.head<3>()).norm();
  return std::min(same, crossed);
}

void raw_pair_inputs(const EdgeFeature& a, double la, const EdgeFeature& b, double lb, int inputs, double* out) {
  if (inputs != kEdgeInputs && inputs != kGeometryInputs)
    throw std::invalid_argument("the stitch model takes " + std::to_string(kEdgeInputs) + " or " +
                                std::to_string(kGeometryInputs) + " inputs, not " + std::to_string(inputs));
  for (int d = 0; d < 8; ++d) out[d] = a[d], out[d + 8] = b[d];
  if (inputs == kEdgeInputs) return;
  out[16] = la;
  out[17] = lb;
  out[18] = std::abs(la - lb) / std::max({la, lb, 1e-9});
  out[19] = edge_distance(a, b);
}

torch::Tensor pair_features(const Pattern& pattern, const std::vector<EdgePair>& pairs, const StitchModelInfo& info) {
  const int inputs = int(info.feature_min.size());
  const bool lengths = inputs == kGeometryInputs;
  // Each edge's feature and length once, not once per pair.
  struct EdgeInputs {
    EdgeFeature feature;
    double length = 0;
  };
  std::map<std::string, std::vector<EdgeInputs>> edges;
  for (const Panel& panel : pattern.panels) {
    std::vector<EdgeInputs>& list = edges[panel.name];
    for (size_t e = 0; e < panel.edges.size(); ++e)
      list.push_back({edge_feature(panel, int(e)), lengths ? edge_length(panel, int(e)) : 0.0});
  }
  torch::Tensor out = torch::empty({long(pairs.size()), inputs}, torch::kFloat32);
  float* row = out.data_ptr<float>();
  double raw[kGeometryInputs];
  for (size_t k = 0; k < pairs.size(); ++k, row += inputs) {
    const EdgeInputs& a = edges.at(pairs[k].a.panel).at(size_t(pairs[k].a.edge));
    const EdgeInputs& b = edges.at(pairs[k].b.panel).at(size_t(pairs[k].b.edge));
    raw_pair_inputs(a.feature, a.length, b.feature, b.length, inputs, raw);
    for (int d = 0; d < inputs; ++d)
      row[d] = float((raw[d] - info.feature_min[size_t(d)]) / info.feature_range[size_t(d)]);
  }
  return out;
}

namespace {

using Side = std::tuple<std::string, int, int>;  // panel class, edge, edge count

// The kind of seam between two sides, the smaller side first.
SeamKind kind_of(Side x, Side y) {
  if (y < x) std::swap(x, y);
  return {std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<0>(y), std::get<1>(y), std::get<2>(y)};
}

std::string class_of(const Panel& p) { return p.panel_class.empty() ? p.name : p.panel_class; }

}  // namespace

SeamKind seam_kind(const Pattern& pattern, const EdgeRef& a, const EdgeRef& b) {
  auto side = [&](const EdgeRef& r) {
    const Panel* p = pattern.find(r.panel);
    if (!p) throw std::invalid_argument("seam_kind: no panel '" + r.panel + "'");
    return Side{class_of(*p), r.edge, static_cast<int>(p->edges.size())};
  };
  return kind_of(side(a), side(b));
}

std::set<SeamKind> seam_kinds(const std::vector<Pattern>& patterns) {
  std::set<SeamKind> out;
  for (const Pattern& p : patterns)
    for (const Stitch& s : p.stitches) out.insert(seam_kind(p, s.a, s.b));
  return out;
}

std::vector<std::string> class_set(const Pattern& pattern) {
  std::set<std::string> names;
  for (const Panel& p : pattern.panels) names.insert(class_of(p));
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

StitchModelInfo seams_of_parts(const StitchModelInfo& info, const Pattern& pattern) {
  const std::vector<std::string> classes = class_set(pattern);
  if (info.garment_seams.count(classes)) return info;
  std::set<SeamKind> parts;  // the seams of training garments made of the pattern's classes only
  for (const auto& [garment, kinds] : info.garment_seams)
    if (std::includes(classes.begin(), classes.end(), garment.begin(), garment.end()))
      parts.insert(kinds.begin(), kinds.end());
  std::set<std::pair<std::string, std::string>> sewn;  // the class pairs those garments sew
  for (const SeamKind& k : parts) sewn.insert({k.class_a, k.class_b});
  StitchModelInfo out = info;
  for (auto it = out.seams.begin(); it != out.seams.end();)
    it = sewn.count({it->class_a, it->class_b}) && !parts.count(*it) ? out.seams.erase(it) : std::next(it);
  return out;
}

namespace {

// predict_stitches by the kinds of seam of `info` as they are.
std::vector<Stitch> stitches_by(const StitchMlp& model, const StitchModelInfo& info, const Pattern& pattern,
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

}  // namespace

std::vector<Stitch> predict_stitches(const StitchMlp& model, const StitchModelInfo& info, const Pattern& pattern,
                                     double threshold, std::vector<ScoredPair>* scores) {
  return stitches_by(model, seams_of_parts(info, pattern), pattern, threshold, scores);
}

namespace {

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
  std::set<std::pair<Shape, std::string>> shape_classes;                  // a shape sewn to a class, in any shape
  std::set<std::tuple<std::string, int, int, std::string>> edge_classes;  // class, edge, edge count; class

  SeamRules(const Pattern& pattern, const StitchModelInfo& info) {
    const auto same = info.garment_seams.find(class_set(pattern));
    same_garments = same != info.garment_seams.end();
    seams = same_garments ? &same->second : &info.seams;
    for (const SeamKind& k : *seams) {
      shapes.insert({{k.class_a, k.edges_a}, {k.class_b, k.edges_b}});
      classes.insert({k.class_a, k.class_b});
      shape_classes.insert({{k.class_a, k.edges_a}, k.class_b});
      shape_classes.insert({{k.class_b, k.edges_b}, k.class_a});
      edge_classes.insert({k.class_a, k.edge_a, k.edges_a, k.class_b});
      edge_classes.insert({k.class_b, k.edge_b, k.edges_b, k.class_a});
    }
  }
  bool refused(const Pattern& pattern, const EdgePair& pair) const {
    if (seams->empty()) return false;
    const SeamKind k = seam_kind(pattern, pair.a, pair.b);
    if (shapes.count({{k.class_a, k.edges_a}, {k.class_b, k.edges_b}})) return !seams->count(k);
    return !classes.count({k.class_a, k.class_b});
  }
  // Some training garment sews a panel of shape a to one of shape b.
  bool sews(const Shape& a, const Shape& b) const { return shapes.count({a, b}) || shapes.count({b, a}); }
  // Some training garment sews a panel of shape a to one of class d, of any shape.
  bool sews(const Shape& a, const std::string& d) const { return shape_classes.count({a, d}) > 0; }
  // Some training garment sews edge `edge` of shape a to a panel of class d.
  bool sews(const Shape& a, int edge, const std::string& d) const {
    return edge_classes.count({a.first, edge, a.second, d}) > 0;
  }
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

// The classes of the pattern that training garments sew to the panel's class
// with one edge more (none where training garments have the pattern's
// classes). Those its own shape is never sewn to where there are such.
// Otherwise, where training garments sew the shape of one edge fewer to
// classes of the pattern they never sew its own shape to, the panel is
// `split_already`, its partners the classes they sew its own shape to (a
// jumpsuit's back read with its waist in two halves, as a sleeveless
// jumpsuit's is, beside sleeves, which only a tee's back of one edge fewer
// has). Otherwise all, and `shape_known` (a tee's back has the 8 edges of a
// sleeveless jumpsuit's back, whose edges 0 and 1 are its waist).
struct SplitQuestion {
  std::set<std::string> partners;
  bool shape_known = false;
  bool split_already = false;
};

SplitQuestion split_question(const Pattern& pattern, const Panel& panel, const SeamRules& rules) {
  SplitQuestion unknown, known, already;
  known.shape_known = true;
  already.split_already = true;
  if (rules.same_garments) return unknown;
  const std::string c = class_of(panel);
  const int n = static_cast<int>(panel.edges.size());
  bool fewer = false;  // some class is sewn to the shape of one edge fewer, never to this one
  for (const Panel& other : pattern.panels) {
    const std::string d = class_of(other);
    const SeamRules::Shape o{d, static_cast<int>(other.edges.size())};
    if (d == c) continue;
    if (rules.sews({c, n + 1}, o)) (rules.sews({c, n}, o) ? known : unknown).partners.insert(d);
    if (rules.sews({c, n}, o)) already.partners.insert(d);
    fewer |= rules.sews({c, n - 1}, o) && !rules.sews({c, n}, o);
  }
  if (!unknown.partners.empty()) return unknown;
  return fewer && !already.partners.empty() ? already : known;
}

// The kinds of seam for a panel of class c whose edge `split` of n is split:
// to shapes of classes other than `partners` (which sew the halves), it is
// sewn as its n-edge shape is, edges after the split one higher, in place of
// the n + 1 shape's seams with them (another garment's, whose extra edge lies
// elsewhere). A tee's back split at its hem is sewn to its sleeves as a
// tee's back is, not as a 9-edge back with its neck in two halves.
StitchModelInfo carried_over(const StitchModelInfo& info, const std::set<std::string>& partners, const std::string& c,
                             int n, int split) {
  StitchModelInfo out = info;
  // Training garments with partner classes have their n-edge shape split
  // already (a sleeveless jumpsuit's back of 8 edges, its waist in two): the
  // seams only they make are not the n-edge shape's to carry over.
  std::set<SeamKind> split_already, whole;
  for (const auto& [garment, kinds] : info.garment_seams) {
    const bool partnered =
        std::any_of(garment.begin(), garment.end(), [&](const std::string& d) { return partners.count(d) > 0; });
    (partnered ? split_already : whole).insert(kinds.begin(), kinds.end());
  }
  std::set<SeamRules::Shape> carried;  // the shapes whose seams with the n-edge shape are carried over
  std::vector<SeamKind> added;
  for (const SeamKind& k : info.seams) {
    const bool on_a = k.class_a == c && k.edges_a == n, on_b = k.class_b == c && k.edges_b == n;
    if (on_a == on_b) continue;  // not this shape, or this shape on both sides
    if (split_already.count(k) && !whole.count(k)) continue;
    const SeamRules::Shape other =
        on_a ? SeamRules::Shape{k.class_b, k.edges_b} : SeamRules::Shape{k.class_a, k.edges_a};
    if (partners.count(other.first)) continue;
    carried.insert(other);
    const int edge = on_a ? k.edge_a : k.edge_b;
    if (edge == split) continue;
    added.push_back(
        kind_of({c, edge < split ? edge : edge + 1, n + 1}, {other.first, on_a ? k.edge_b : k.edge_a, other.second}));
  }
  for (auto it = out.seams.begin(); it != out.seams.end();) {
    const bool on_a = it->class_a == c && it->edges_a == n + 1, on_b = it->class_b == c && it->edges_b == n + 1;
    const SeamRules::Shape other =
        on_a ? SeamRules::Shape{it->class_b, it->edges_b} : SeamRules::Shape{it->class_a, it->edges_a};
    it = on_a != on_b && carried.count(other) ? out.seams.erase(it) : std::next(it);
  }
  out.seams.insert(added.begin(), added.end());
  return out;
}

// Two edges continue each other where their directions where they meet
// differ by at most this (radians): the halves of a waist, not an armhole
// and a shoulder.
constexpr double kMergeAngle = 25.0 * 3.14159265358979323846 / 180.0;

// A joined seam counts where the model finds it more likely than not (the
// read-out's threshold is lower: it is tuned for recall).
constexpr double kMergeSure = 0.5;

// The classes of the pattern that training garments sew to the panel's class
// with one edge fewer, never with its own count (`fewer`: a waistband, sewn
// to a bodice whose waist is one edge, beside a bodice read with its waist in
// two halves), and those they sew to its own count, never to one edge fewer
// (`own`: trousers, sewn to a sleeveless jumpsuit's bodice of that shape);
// the partners in any shape (a dress's waistband has one edge fewer than
// trousers' do). Of every training garment (the rules of all their kinds of
// seam, not those of seams_of_parts): a hooded tee's back with its neck in
// two halves has the edge count of a hooded jacket's, which is sewn to
// sleeves and a front as a tee's back of one edge fewer is. Both empty
// where training garments have the pattern's classes.
struct MergeQuestion {
  std::set<std::string> fewer, own;
};

MergeQuestion merge_question(const Pattern& pattern, const Panel& panel, const SeamRules& rules) {
  MergeQuestion out;
  if (rules.same_garments) return out;
  const std::string c = class_of(panel);
  const int n = static_cast<int>(panel.edges.size());
  for (const Panel& other : pattern.panels) {
    const std::string d = class_of(other);
    if (d == c) continue;
    const bool fewer = rules.sews({c, n - 1}, d), own = rules.sews({c, n}, d);
    if (fewer && !own) out.fewer.insert(d);
    if (own && !fewer) out.own.insert(d);
  }
  return out;
}

double probability_of(const std::vector<ScoredPair>& scores, const Stitch& st) {
  for (const ScoredPair& sp : scores)
    if ((sp.pair.a == st.a && sp.pair.b == st.b) || (sp.pair.a == st.b && sp.pair.b == st.a)) return sp.probability;
  return 0;
}

}  // namespace

std::vector<Stitch> predict_stitches_splitting(const StitchMlp& model, const StitchModelInfo& info, Pattern& pattern,
                                               double threshold, std::vector<EdgeRef>* splits,
                                               std::vector<EdgeRef>* merges) {
  const StitchModelInfo parts = seams_of_parts(info, pattern);  // a split changes no panel's class
  std::vector<ScoredPair> scores;
  std::vector<Stitch> stitches = stitches_by(model, parts, pattern, threshold, &scores);
  const SeamRules rules(pattern, parts);
  const SeamRules every_kind(pattern, info);  // what any training garment does, for the merges
  StitchModelInfo current = parts;            // with the kinds the splits so far carry over
  std::set<SeamRules::Shape> split_shapes;    // one panel of a shape is split: the kinds carried are the shape's
  std::set<std::string> split_panels;         // a panel split is not merged
  // A panel with one edge too many for the classes that want it shorter
  // (merge_question) has each two neighbouring edges merged in turn
  // (merge_edges) that continue each other (within kMergeAngle: one line in
  // two pieces, not a corner). A merge counts where the joined edge is then sewn, more likely
  // than not (kMergeSure), to a panel of those classes, and is an edge that
  // training garments sew to that class (the bodice's waist to the
  // waistband, in whatever shape), and where the panel is then sewn to none
  // of the classes that want its own count (trousers, which want the halves:
  // a hooded tee's back whose armhole and side seam meet nearly in line
  // stays as it is). The most probable joined seam is kept.
  auto merge = [&](size_t i) {
    const MergeQuestion question = merge_question(pattern, pattern.panels[i], every_kind);
    const std::set<std::string>& fewer = question.fewer;
    const int n = static_cast<int>(pattern.panels[i].edges.size());
    if (fewer.empty() || n < 4) return false;
    const std::string panel = pattern.panels[i].name;
    int chosen = -1;
    double best = 0;
    Pattern chosen_pattern;
    std::vector<Stitch> chosen_stitches;
    std::vector<ScoredPair> chosen_scores;
    for (int e = 0; e < n; ++e) {
      const int next = (e + 1) % n;
      const Eigen::Vector2d in = edge_tangent(pattern.panels[i], e, 1), out = edge_tangent(pattern.panels[i], next, 0);
      const bool in_line = in.dot(out) >= std::cos(kMergeAngle) * in.norm() * out.norm();
      if (!in_line) continue;  // a corner: two edges, not one in two
      Pattern candidate = pattern;
      try {
        merge_edges(candidate.panels[i], e);
      } catch (const std::invalid_argument&) {
        continue;  // the two edges close on one point
      }
      const int joined = e == n - 1 ? 0 : e;
      std::vector<ScoredPair> candidate_scores;
      std::vector<Stitch> found = stitches_by(model, current, candidate, threshold, &candidate_scores);
      double probability = 0;
      bool own = false;  // sewn to a class that wants the halves
      for (const Stitch& st : found)
        for (const auto& [mine, theirs] : {std::pair{st.a, st.b}, std::pair{st.b, st.a}}) {
          if (mine.panel != panel) continue;
          const std::string d = class_of(*candidate.find(theirs.panel));
          own |= question.own.count(d) > 0;
          if (mine.edge == joined && fewer.count(d) && rules.sews({class_of(pattern.panels[i]), n - 1}, joined, d))
            probability = probability_of(candidate_scores, st);
        }
      if (own || probability <= std::max(best, kMergeSure)) continue;
      best = probability;
      chosen = e;
      chosen_pattern = std::move(candidate);
      chosen_stitches = std::move(found);
      chosen_scores = std::move(candidate_scores);
    }
    if (chosen < 0) return false;
    if (merges) merges->push_back({panel, chosen});
    pattern = std::move(chosen_pattern);
    stitches = std::move(chosen_stitches);
    scores = std::move(chosen_scores);
    return true;
  };
  for (size_t i = 0; i < pattern.panels.size(); ++i) {
    const SplitQuestion question = split_question(pattern, pattern.panels[i], rules);
    const std::string panel = pattern.panels[i].name, c = class_of(pattern.panels[i]);
    // The shape the panel has before its split.
    const int n = static_cast<int>(pattern.panels[i].edges.size()) - (question.split_already ? 1 : 0);
    if (question.partners.empty() || split_shapes.count({c, n})) continue;
    // The stitches of the halves (edges `first` and `first + 1`) to panels of
    // those classes: their probabilities summed, how many are sewn as a
    // training garment sews them, and to which panels.
    struct HalfSeams {
      double probability = 0;
      int known_seams = 0;
      std::set<std::string> to;
    };
    auto half_seams = [&](const Pattern& p, const std::vector<Stitch>& found, const std::vector<ScoredPair>& s,
                          int first) {
      HalfSeams out;
      for (const Stitch& st : found)
        for (const auto& [mine, theirs] : {std::pair{st.a, st.b}, std::pair{st.b, st.a}}) {
          if (mine.panel != panel || (mine.edge != first && mine.edge != first + 1)) continue;
          if (!question.partners.count(class_of(*p.find(theirs.panel)))) continue;
          out.probability += probability_of(s, st);
          out.known_seams += rules.seams->count(seam_kind(p, st.a, st.b)) ? 1 : 0;
          out.to.insert(theirs.panel);
        }
      return out;
    };
    // A split counts where both halves are sewn to panels of those classes
    // as a training garment sews them (and, where the panel's shape is sewn
    // to those classes too, more probably than the panel was to the same
    // panels); the most probable such split is kept.
    int chosen = -1;
    double best = 0;
    Pattern chosen_pattern;
    std::vector<Stitch> chosen_stitches;
    std::vector<ScoredPair> chosen_scores;
    StitchModelInfo chosen_info;
    for (int e = 0; e < n; ++e) {
      Pattern candidate = pattern;
      if (!question.split_already) {
        if (edge_length(pattern.panels[i], e) < 1e-6) continue;  // no middle to split at
        split_edge(candidate.panels[i], e);
      }
      // First with every class in question held to the n + 1 shape's seams;
      // then only those the halves are sewn to, the rest as the n-edge shape.
      StitchModelInfo carried = carried_over(current, question.partners, c, n, e);
      std::vector<ScoredPair> candidate_scores;
      std::vector<Stitch> found = stitches_by(model, carried, candidate, threshold, &candidate_scores);
      HalfSeams halves = half_seams(candidate, found, candidate_scores, e);
      std::set<std::string> half_classes;
      for (const std::string& name : halves.to) half_classes.insert(class_of(*candidate.find(name)));
      if (halves.known_seams == 2 && half_classes != question.partners) {
        carried = carried_over(current, half_classes, c, n, e);
        found = stitches_by(model, carried, candidate, threshold, &candidate_scores);
        halves = half_seams(candidate, found, candidate_scores, e);
      }
      if (halves.known_seams != 2 || halves.probability <= best) continue;
      if (question.shape_known) {
        double before = 0;
        for (const Stitch& st : stitches)
          if ((st.a.panel == panel && halves.to.count(st.b.panel)) ||
              (st.b.panel == panel && halves.to.count(st.a.panel)))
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
    if (splits && !question.split_already) splits->push_back({panel, chosen});
    if (!question.split_already) split_panels.insert(panel);
    split_shapes.insert({c, n});
    pattern = std::move(chosen_pattern);
    stitches = std::move(chosen_stitches);
    scores = std::move(chosen_scores);
    current = std::move(chosen_info);
  }
  // Merges come after the splits: a waistband read with its bottom in one
  // edge is split for the trousers first, which then leave the bodice's
  // halves to it.
  for (size_t i = 0; i < pattern.panels.size(); ++i)
    if (!split_panels.count(pattern.panels[i].name)) merge(i);
  pattern.stitches = stitches;
  return stitches;
}

}  // namespace nt::nn
