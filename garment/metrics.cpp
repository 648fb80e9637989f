// SPDX-License-Identifier: BSD-3-Clause
#include "garment/metrics.hpp"

#include "garment/geometry.hpp"
#include "garment/placement.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace nt {
namespace {

std::optional<int> class_of(const Panel& panel, const PanelClasses& classes) {
  return classes.index_of(panel.panel_class.empty() ? panel.name : panel.panel_class);
}

std::map<int, const Panel*> panels_by_class(const Pattern& pattern, const PanelClasses& classes) {
  std::map<int, const Panel*> out;
  for (const Panel& p : pattern.panels)
    if (const auto c = class_of(p, classes)) out.emplace(*c, &p);
  return out;
}

using EdgeKey = std::pair<int, int>;            // (class, edge)
using StitchKey = std::pair<EdgeKey, EdgeKey>;  // ordered: first < second

std::set<StitchKey> cross_panel_stitches(const Pattern& pattern, const PanelClasses& classes) {
  std::map<std::string, int> class_by_name;
  for (const Panel& p : pattern.panels)
    if (const auto c = class_of(p, classes)) class_by_name[p.name] = *c;
  std::set<StitchKey> out;
  for (const Stitch& s : pattern.stitches) {
    const auto a = class_by_name.find(s.a.panel), b = class_by_name.find(s.b.panel);
    if (a == class_by_name.end() || b == class_by_name.end() || a->second == b->second) continue;
    EdgeKey ka{a->second, s.a.edge}, kb{b->second, s.b.edge};
    if (kb < ka) std::swap(ka, kb);
    out.insert({ka, kb});
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> panel_point_list(const Panel& panel, int edge_count) {
  std::vector<Eigen::Vector2d> points;
  const int available = std::min(edge_count, static_cast<int>(panel.edges.size()));
  Eigen::Vector2d end = panel.vertices.empty() ? Eigen::Vector2d::Zero() : panel.vertices.front();
  for (int i = 0; i < available; ++i) {
    const Edge& e = panel.edges[static_cast<std::size_t>(i)];
    points.push_back(panel.vertices.at(static_cast<std::size_t>(e.start)));
    points.push_back(control_point(panel, i));
    end = panel.vertices.at(static_cast<std::size_t>(e.end));
  }
  while (static_cast<int>(points.size()) < 2 * edge_count) points.push_back(end);
  return points;
}

double panel_l2_cm(const Panel& truth, const Panel& prediction) {
  const int n = static_cast<int>(truth.edges.size());
  if (n == 0) return 0.0;
  std::vector<Eigen::Vector2d> t = panel_point_list(truth, n), p = panel_point_list(prediction, n);
  Eigen::Vector2d mean_t = Eigen::Vector2d::Zero(), mean_p = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    mean_t += t[i];
    mean_p += p[i];
  }
  mean_t /= static_cast<double>(t.size());
  mean_p /= static_cast<double>(p.size());
  double sum = 0;
  for (std::size_t i = 0; i < t.size(); ++i) sum += ((t[i] - mean_t) - (p[i] - mean_p)).norm();
  return sum / static_cast<double>(t.size());
}

double rotation_l2(const Panel& truth, const Panel& prediction) {
  const Eigen::Vector4d q = quaternion_xyzw(quaternion_from_euler_deg(truth.rotation_deg));
  const Eigen::Vector4d p = quaternion_xyzw(quaternion_from_euler_deg(prediction.rotation_deg));
  return std::min((q - p).norm(), (q + p).norm());
}

double translation_l2_cm(const Panel& truth, const Panel& prediction) {
  return (universal_translation(truth) - universal_translation(prediction)).norm();
}

PatternMetrics evaluate_pattern(const Pattern& truth, const Pattern& prediction, const PanelClasses& classes,
                                const std::vector<std::string>& open_loops) {
  const std::map<int, const Panel*> true_panels = panels_by_class(truth, classes);
  const std::map<int, const Panel*> predicted = panels_by_class(prediction, classes);
  const std::set<std::string> open(open_loops.begin(), open_loops.end());
  PatternMetrics m;
  m.true_panels = static_cast<int>(true_panels.size());
  m.predicted_panels = static_cast<int>(predicted.size());
  m.panel_count_correct = m.true_panels == m.predicted_panels;
  int right_edge_counts = 0;
  for (const auto& [cls, t] : true_panels) {
    const auto it = predicted.find(cls);
    if (it == predicted.end()) continue;
    const Panel& p = *it->second;
    ++m.matched_panels;
    if (p.edges.size() == t->edges.size() && open.count(p.name) == 0) ++right_edge_counts;
    m.panel_l2_sum_cm += panel_l2_cm(*t, p);
    m.rotation_l2_sum += rotation_l2(*t, p);
    m.translation_l2_sum_cm += translation_l2_cm(*t, p);
  }
  m.edge_count_accuracy = m.true_panels ? static_cast<double>(right_edge_counts) / m.true_panels : 1.0;

  const std::set<StitchKey> true_stitches = cross_panel_stitches(truth, classes);
  const std::set<StitchKey> predicted_stitches = cross_panel_stitches(prediction, classes);
  std::size_t hits = 0;
  for (const StitchKey& s : predicted_stitches) hits += true_stitches.count(s);
  if (!predicted_stitches.empty()) m.stitch_precision = static_cast<double>(hits) / predicted_stitches.size();
  if (!true_stitches.empty()) m.stitch_recall = static_cast<double>(hits) / true_stitches.size();
  return m;
}

MetricsSummary summarize(const std::vector<PatternMetrics>& metrics, bool stitches_only_with_right_panel_count) {
  MetricsSummary s;
  int panels = 0, precision_count = 0, recall_count = 0;
  for (const PatternMetrics& m : metrics) {
    ++s.patterns;
    s.panel_count_accuracy += m.panel_count_correct ? 1.0 : 0.0;
    s.edge_count_accuracy += m.edge_count_accuracy;
    panels += m.matched_panels;
    s.panel_l2_cm += m.panel_l2_sum_cm;
    s.rotation_l2 += m.rotation_l2_sum;
    s.translation_l2_cm += m.translation_l2_sum_cm;
    if (stitches_only_with_right_panel_count && !m.panel_count_correct) continue;
    if (m.stitch_precision || m.stitch_recall) ++s.stitch_patterns;
    if (m.stitch_precision) {
      s.stitch_precision += *m.stitch_precision;
      ++precision_count;
    }
    if (m.stitch_recall) {
      s.stitch_recall += *m.stitch_recall;
      ++recall_count;
    }
  }
  if (s.patterns) {
    s.panel_count_accuracy /= s.patterns;
    s.edge_count_accuracy /= s.patterns;
  }
  if (panels) {
    s.panel_l2_cm /= panels;
    s.rotation_l2 /= panels;
    s.translation_l2_cm /= panels;
  }
  if (precision_count) s.stitch_precision /= precision_count;
  if (recall_count) s.stitch_recall /= recall_count;
  return s;
}

void MetricsAggregate::add(const std::string& garment_type, const PatternMetrics& metrics) {
  by_type_[garment_type].push_back(metrics);
}

MetricsSummary MetricsAggregate::overall(bool stitches_only_with_right_panel_count) const {
  std::vector<PatternMetrics> all;
  for (const auto& [type, list] : by_type_) all.insert(all.end(), list.begin(), list.end());
  return summarize(all, stitches_only_with_right_panel_count);
}

std::map<std::string, MetricsSummary> MetricsAggregate::per_type(bool stitches_only_with_right_panel_count) const {
  std::map<std::string, MetricsSummary> out;
  for (const auto& [type, list] : by_type_) out[type] = summarize(list, stitches_only_with_right_panel_count);
  return out;
}

}  // namespace nt
