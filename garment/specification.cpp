// SPDX-License-Identifier: BSD-3-Clause
#include "garment/specification.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"
#include "garment/geometry.hpp"
#include "garment/json_io.hpp"
#include "garment/validate.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace nt {
namespace {

using json_io::Cursor;
using json_io::Json;

[[noreturn]] void raise_pattern_error(const std::string& message) { throw PatternError(message); }

// How the file states its lengths, curvatures and loops.
struct FileConventions {
  double units_in_meter = 100;
  bool absolute_curvature = false;
  bool normalized_edge_loops = false;
};

FileConventions read_properties(const Cursor& root, Pattern& pattern) {
  FileConventions conventions;
  if (!root.has("properties")) return conventions;
  const Cursor properties = root.member("properties");
  properties.require_object();
  if (properties.has("curvature_coords")) {
    const Cursor coords = properties.member("curvature_coords");
    const std::string value = coords.string();
    if (value == "absolute")
      conventions.absolute_curvature = true;
    else if (value != "relative")
      coords.fail("unknown value '" + value + "' (expected \"relative\" or \"absolute\")");
  }
  if (properties.has("units_in_meter")) {
    const Cursor units = properties.member("units_in_meter");
    conventions.units_in_meter = units.number();
    if (!(conventions.units_in_meter > 0)) units.fail("must be positive (100 = centimetres)");
  }
  if (properties.has("normalized_edge_loops"))
    conventions.normalized_edge_loops = properties.member("normalized_edge_loops").boolean();
  const Json extra =
      json_io::unknown_members(properties.value(), {"curvature_coords", "units_in_meter", "normalized_edge_loops"});
  if (!extra.empty()) pattern.extra_properties = extra.dump();
  return conventions;
}

Edge read_edge(const Cursor& c) {
  c.require_object();
  c.reject_unknown({"endpoints", "curvature"});
  const Cursor endpoints = c.member("endpoints");
  if (endpoints.size() != 2)
    endpoints.fail("expected 2 vertex indices, got " + std::to_string(endpoints.size()) + " values");
  Edge edge;
  edge.start = endpoints.element(0).integer();
  edge.end = endpoints.element(1).integer();
  if (c.has("curvature")) {
    edge.curved = true;
    edge.curvature = c.member("curvature").numbers(2);
  }
  return edge;
}

Panel read_panel(const std::string& name, const Cursor& c) {
  c.require_object();
  Panel panel;
  panel.name = name;
  const Cursor vertices = c.member("vertices");
  for (std::size_t i = 0; i < vertices.size(); ++i) panel.vertices.push_back(vertices.element(i).numbers(2));
  const Cursor edges = c.member("edges");
  for (std::size_t i = 0; i < edges.size(); ++i) panel.edges.push_back(read_edge(edges.element(i)));
  panel.translation = c.member("translation").numbers(3);
  panel.rotation_deg = c.member("rotation").numbers(3);
  if (c.has("panel_class")) panel.panel_class = c.member("panel_class").string();
  const Json extra =
      json_io::unknown_members(c.value(), {"vertices", "edges", "translation", "rotation", "panel_class"});
  if (!extra.empty()) panel.extra_json = extra.dump();
  return panel;
}

Stitch read_stitch(const Cursor& c) {
  if (c.size() != 2) c.fail("a stitch joins 2 edges, got " + std::to_string(c.size()) + " entries");
  EdgeRef sides[2];
  for (std::size_t i = 0; i < 2; ++i) {
    const Cursor side = c.element(i);
    side.require_object();
    side.reject_unknown({"panel", "edge"});
    sides[i].panel = side.member("panel").string();
    sides[i].edge = side.member("edge").integer();
  }
  return {sides[0], sides[1]};
}

void read_pattern(const Cursor& c, Pattern& pattern) {
  c.require_object();
  const Cursor panels = c.member("panels");
  for (const std::string& name : panels.keys()) pattern.panels.push_back(read_panel(name, panels.member(name)));
  if (c.has("stitches")) {
    const Cursor stitches = c.member("stitches");
    for (std::size_t i = 0; i < stitches.size(); ++i) pattern.stitches.push_back(read_stitch(stitches.element(i)));
  }
  if (c.has("panel_order")) pattern.panel_order = c.member("panel_order").strings();
  const Json extra = json_io::unknown_members(c.value(), {"panels", "stitches", "panel_order"});
  if (!extra.empty()) pattern.extra_pattern = extra.dump();
}

// Panels in panel_order, then any it does not list (in their current order).
std::vector<const Panel*> ordered_panels(const Pattern& pattern) {
  std::vector<const Panel*> ordered;
  for (const std::string& name : pattern.panel_order)
    if (const Panel* panel = pattern.find(name)) ordered.push_back(panel);
  for (const Panel& panel : pattern.panels)
    if (std::find(ordered.begin(), ordered.end(), &panel) == ordered.end()) ordered.push_back(&panel);
  return ordered;
}

void convert_to_model_conventions(Pattern& pattern, const FileConventions& file) {
  if (file.units_in_meter != 100) {
    // value * 100 / u rather than value * (100 / u): exact for u = 1 and u = 1000.
    for (Panel& panel : pattern.panels) {
      for (Eigen::Vector2d& v : panel.vertices) v = v * 100.0 / file.units_in_meter;
      panel.translation = panel.translation * 100.0 / file.units_in_meter;
      if (file.absolute_curvature)
        for (Edge& e : panel.edges)
          if (e.curved) e.curvature = e.curvature * 100.0 / file.units_in_meter;
    }
  }
  if (file.absolute_curvature) {
    for (Panel& panel : pattern.panels)
      for (Edge& e : panel.edges)
        if (e.curved) e.curvature = relative_curvature(panel.vertices[e.start], panel.vertices[e.end], e.curvature);
  }
  // A file may say its loops are normalized when one is not (a curve bulging
  // so far that the loop turns the other way): what it says is checked.
  const bool normalized =
      file.normalized_edge_loops && std::all_of(pattern.panels.begin(), pattern.panels.end(),
                                                [](const Panel& p) { return edge_loop_is_normalized(p); });
  if (!normalized) normalize_edge_loops(pattern);
}

Json vector_json(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

Json panel_json(const Panel& panel) {
  Json out = Json::object();
  out["translation"] = vector_json(panel.translation);
  out["rotation"] = vector_json(panel.rotation_deg);
  Json vertices = Json::array();
  for (const Eigen::Vector2d& v : panel.vertices) vertices.push_back(vector_json(v));
  out["vertices"] = vertices;
  Json edges = Json::array();
  for (const Edge& e : panel.edges) {
    Json edge = Json::object();
    edge["endpoints"] = Json::array({e.start, e.end});
    if (e.curved) edge["curvature"] = vector_json(e.curvature);
    edges.push_back(edge);
  }
  out["edges"] = edges;
  if (!panel.panel_class.empty()) out["panel_class"] = panel.panel_class;
  json_io::merge_object_text(out, panel.extra_json, "panel '" + panel.name + "' extra_json", raise_pattern_error);
  return out;
}

std::string pattern_label(const Pattern& pattern) {
  return pattern.name.empty() ? std::string("pattern") : "pattern '" + pattern.name + "'";
}

std::string sample_name(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  const std::string suffix = "_specification";
  if (stem == "specification") {
    const std::string folder = file.parent_path().filename().string();
    return folder.empty() ? stem : folder;
  }
  if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
    return stem.substr(0, stem.size() - suffix.size());
  return stem;
}

}  // namespace

Pattern parse_specification(const std::string& json_text, const std::string& source_name) {
  const Json document = json_io::parse(json_text, source_name, raise_pattern_error);
  const Cursor root(document, source_name, "", raise_pattern_error);
  root.require_object();
  Pattern pattern;
  const FileConventions conventions = read_properties(root, pattern);
  read_pattern(root.member("pattern"), pattern);
  const Json extra = json_io::unknown_members(document, {"pattern", "properties"});
  if (!extra.empty()) pattern.extra_json = extra.dump();

  validate(pattern, source_name);
  if (!pattern.panel_order.empty()) {
    std::vector<Panel> ordered;
    for (const Panel* panel : ordered_panels(pattern)) ordered.push_back(*panel);
    pattern.panels = std::move(ordered);
  }
  convert_to_model_conventions(pattern, conventions);
  return pattern;
}

Pattern read_specification(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError("cannot read " + file.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError("cannot read " + file.string() + ": " + std::strerror(errno));
  Pattern pattern = parse_specification(text.str(), file.string());
  pattern.name = sample_name(file);
  return pattern;
}

std::string format_specification(const Pattern& pattern) {
  validate(pattern, pattern_label(pattern));
  bool normalized = true;
  Json panels = Json::object();
  for (const Panel* panel : ordered_panels(pattern)) {
    panels[panel->name] = panel_json(*panel);
    normalized = normalized && edge_loop_is_normalized(*panel);
  }
  Json stitches = Json::array();
  for (const Stitch& s : pattern.stitches) {
    Json stitch = Json::array();
    for (const EdgeRef* side : {&s.a, &s.b}) {
      Json entry = Json::object();
      entry["panel"] = side->panel;
      entry["edge"] = side->edge;
      stitch.push_back(entry);
    }
    stitches.push_back(stitch);
  }

  Json pattern_json = Json::object();
  pattern_json["panels"] = panels;
  pattern_json["stitches"] = stitches;
  if (!pattern.panel_order.empty()) pattern_json["panel_order"] = pattern.panel_order;
  json_io::merge_object_text(pattern_json, pattern.extra_pattern, pattern_label(pattern) + " extra_pattern",
                             raise_pattern_error);

  Json properties = Json::object();
  properties["curvature_coords"] = "relative";
  properties["units_in_meter"] = 100;
  properties["normalized_edge_loops"] = normalized;
  json_io::merge_object_text(properties, pattern.extra_properties, pattern_label(pattern) + " extra_properties",
                             raise_pattern_error);

  Json root = Json::object();
  root["pattern"] = pattern_json;
  root["properties"] = properties;
  json_io::merge_object_text(root, pattern.extra_json, pattern_label(pattern) + " extra_json", raise_pattern_error);
  return json_io::format(root);
}

void write_specification(const Pattern& pattern, const std::filesystem::path& file) {
  write_file_atomic(file, format_specification(pattern));
}

}  // namespace nt
