// SPDX-License-Identifier: BSD-3-Clause
#include "nn/evaluate.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

namespace nt::nn {
namespace {

std::string row(const std::string& label, const MetricsSummary& m) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "| %s | %d | %.2f | %.1f %% | %.1f %% | %.3f | %.2f |\n", label.c_str(), m.patterns,
                m.panel_l2_cm, 100 * m.panel_count_accuracy, 100 * m.edge_count_accuracy, m.rotation_l2,
                m.translation_l2_cm);
  return buf;
}

std::string stitch_row(const std::string& label, const MetricsSummary& m) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "| %s | %d | %.1f %% | %.1f %% |\n", label.c_str(), m.stitch_patterns,
                100 * m.stitch_precision, 100 * m.stitch_recall);
  return buf;
}

nlohmann::json summary_json(const MetricsSummary& m) {
  return {{"patterns", m.patterns},
          {"panel_l2_cm", m.panel_l2_cm},
          {"panel_count_accuracy", m.panel_count_accuracy},
          {"edge_count_accuracy", m.edge_count_accuracy},
          {"rotation_l2", m.rotation_l2},
          {"translation_l2_cm", m.translation_l2_cm},
          {"stitch_precision", m.stitch_precision},
          {"stitch_recall", m.stitch_recall},
          {"stitch_patterns", m.stitch_patterns}};
}

}  // namespace

int training_points(const ShapeModelInfo& info, int fallback) {
  if (info.training_json.empty()) return fallback;
  const nlohmann::json j = nlohmann::json::parse(info.training_json, nullptr, false);
  return j.is_object() && j.contains("points") && j["points"].is_number_integer() ? j["points"].get<int>() : fallback;
}

std::string evaluation_markdown(const Evaluation& e) {
  std::ostringstream s;
  s << "Model: `" << e.model << "`\n\n### Table 1: sewing pattern shape\n\n"
    << "| set | patterns | Panel L2 (cm) | #Panels | #Edges | Rot L2 | Transl L2 (cm) "
       "|\n|---|---|---|---|---|---|---|\n";
  for (const auto& set : e.sets) s << row("**" + set.name + "**", set.overall);
  for (const auto& set : e.sets)
    for (const auto& [type, m] : set.per_type) s << row(set.name + " / " + type, m);
  if (e.stitches) {
    s << "\n### Table 2: stitches\n\n| set | patterns | precision | recall |\n|---|---|---|---|\n";
    for (const auto& set : e.sets) s << stitch_row("**" + set.name + "**", set.overall);
    for (const auto& set : e.sets)
      for (const auto& [type, m] : set.per_type) s << stitch_row(set.name + " / " + type, m);
  }
  return s.str();
}

std::string evaluation_json(const Evaluation& e) {
  nlohmann::json j;
  j["model"] = e.model;
  j["stitches"] = e.stitches;
  for (const auto& set : e.sets) {
    j["sets"][set.name]["overall"] = summary_json(set.overall);
    for (const auto& [type, m] : set.per_type) j["sets"][set.name]["per_type"][type] = summary_json(m);
  }
  return j.dump(2) + "\n";
}

}  // namespace nt::nn
