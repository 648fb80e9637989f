// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper's measures of a predicted sewing pattern against the true one
// (FACTS.md "Metrics"). Panels are matched by panel class (Panel::panel_class,
// else the panel's name looked up in the class list); stitches by (class, edge index).
//
//   nt::PatternMetrics m = nt::evaluate_pattern(truth, predicted, classes, open_loops);
//   nt::MetricsAggregate all;
//   all.add("tee", m);
//   nt::MetricsSummary s = all.overall();   // s.panel_l2_cm, s.panel_count_accuracy ...

#include "garment/panel_classes.hpp"
#include "garment/pattern.hpp"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nt {

// Panel L2's point list of the first `edge_count` edges: [v0, c0, v1, c1, ...],
// each edge's start vertex then its Bezier control point (a straight edge's is its
// midpoint), in panel space. A panel with fewer edges is padded with its loop's end
// point, as zero edge rows would be in the network's representation.
std::vector<Eigen::Vector2d> panel_point_list(const Panel& panel, int edge_count);

// Mean Euclidean distance (cm) between corresponding points of the two point
// lists, each first moved to zero mean; the prediction is cut (or padded) to
// the true panel's edge count.
double panel_l2_cm(const Panel& truth, const Panel& prediction);

// Euclidean distance of the (x, y, z, w) quaternions, min(|q - p|, |q + p|):
// q and -q are one rotation, and back panels sit at 180 degrees where w = 0.
double rotation_l2(const Panel& truth, const Panel& prediction);
// Distance (cm) of the universal translations.
double translation_l2_cm(const Panel& truth, const Panel& prediction);

struct PatternMetrics {
  int true_panels = 0;
  int predicted_panels = 0;  // with a class of the list
  bool panel_count_correct = false;
  double edge_count_accuracy = 0;  // fraction of true panels with a counterpart of the right, closed edge count
  int matched_panels = 0;          // true panels with a predicted counterpart
  double panel_l2_sum_cm = 0;      // sums over matched panels (means: divide by matched_panels)
  double rotation_l2_sum = 0;
  double translation_l2_sum_cm = 0;
  // Over cross-panel edge pairs; empty when undefined (nothing predicted / nothing true).
  std::optional<double> stitch_precision;
  std::optional<double> stitch_recall;

  double panel_l2_cm() const { return matched_panels ? panel_l2_sum_cm / matched_panels : 0.0; }
  double rotation_l2() const { return matched_panels ? rotation_l2_sum / matched_panels : 0.0; }
  double translation_l2_cm() const { return matched_panels ? translation_l2_sum_cm / matched_panels : 0.0; }
};

// `open_loops`: predicted panels whose loop did not close (their edge count
// counts as wrong). Panels without a class in `classes` are ignored.
PatternMetrics evaluate_pattern(const Pattern& truth, const Pattern& prediction, const PanelClasses& classes,
                                const std::vector<std::string>& open_loops = {});

struct MetricsSummary {
  int patterns = 0;
  double panel_count_accuracy = 0;  // #Panels: fraction of patterns
  double edge_count_accuracy = 0;   // #Edges: mean over patterns
  double panel_l2_cm = 0;           // means over all matched panels
  double rotation_l2 = 0;
  double translation_l2_cm = 0;
  double stitch_precision = 0;  // means over patterns where defined
  double stitch_recall = 0;
  int stitch_patterns = 0;  // patterns that entered the stitch means
};

// Collects per-pattern metrics by garment type and summarizes them.
class MetricsAggregate {
 public:
  void add(const std::string& garment_type, const PatternMetrics& metrics);
  // stitches_only_with_right_panel_count: the paper's rule for unseen types.
  MetricsSummary overall(bool stitches_only_with_right_panel_count = false) const;
  std::map<std::string, MetricsSummary> per_type(bool stitches_only_with_right_panel_count = false) const;

 private:
  std::map<std::string, std::vector<PatternMetrics>> by_type_;
};

MetricsSummary summarize(const std::vector<PatternMetrics>& metrics, bool stitches_only_with_right_panel_count = false);

}  // namespace nt
