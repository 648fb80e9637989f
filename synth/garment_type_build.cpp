// SPDX-License-Identifier: BSD-3-Clause
// Sampling a design of a garment type and building its sewing pattern.
#include <cmath>
#include <nlohmann/json.hpp>

#include "garment/edge_loops.hpp"
#include "garment/geometry.hpp"
#include "garment/placement.hpp"
#include "garment/validate.hpp"
#include "synth/component.hpp"
#include "synth/garment_type.hpp"

namespace nt::synth {
namespace {

struct Built {
  std::vector<Part> parts;  // in component order
};

const Part& part_named(const GarmentType& type, const Built& built, const std::string& name) {
  for (std::size_t i = 0; i < type.components.size() && i < built.parts.size(); ++i)
    if (type.components[i].name == name) return built.parts[i];
  throw DesignError(type.name + ": component '" + name + "' is not built yet");
}

const Interface& interface_of(const GarmentType& type, const Part& part, const std::string& component,
                              const std::string& iface) {
  auto it = part.interfaces.find(iface);
  if (it == part.interfaces.end())
    throw DesignError(type.name + ": " + component + " made no interface '" + iface + "'");
  return it->second;
}

// The lengths of an upstream interface and the height of its first edge.
Seam seam_of(const Part& part, const Interface& iface) {
  Seam seam;
  for (const auto& e : iface.edges) {
    const NamedPanel& p = part.panel(e.panel);
    seam.lengths_cm.push_back(edge_length(p.panel, p.edge(e.edge)));
  }
  const NamedPanel& first = part.panel(iface.edges.front().panel);
  const Edge& edge = first.panel.edges[first.edge(iface.edges.front().edge)];
  seam.height_cm = to_world(first.panel, first.panel.vertices[edge.start]).y();
  return seam;
}

EdgeRef resolve(const Part& part, const EdgeName& e) { return {e.panel, part.panel(e.panel).edge(e.edge)}; }

}  // namespace

Design sample_design(const GarmentType& type, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Design design;
  for (const auto& spec : type.components)
    for (const auto& [param, range] : spec.params) design.set(spec.name + "." + param, sample_uniform(rng, range));
  return design;
}

Pattern build_pattern(const GarmentType& type, const Design& design, const Landmarks& landmarks,
                      const std::string& name) {
  Built built;
  Pattern pattern;
  pattern.name = name;
  for (const auto& spec : type.components) {
    ComponentInput in{landmarks, design, spec.name, spec.options, {}};
    for (const auto& c : type.connections) {
      if (c.downstream != spec.name) continue;
      const Part& up = part_named(type, built, c.upstream);
      in.seams[c.downstream_interface] = seam_of(up, interface_of(type, up, c.upstream, c.upstream_interface));
    }
    try {
      built.parts.push_back(component_kind(spec.kind).build(in));
    } catch (const DesignError& e) {
      throw DesignError(type.name + ": " + e.what());
    }
  }
  for (std::size_t i = 0; i < built.parts.size(); ++i) {
    for (const auto& p : built.parts[i].panels) {
      if (pattern.find(p.panel.name) != nullptr)
        throw DesignError(type.name + ": two components make a panel '" + p.panel.name + "'");
      pattern.panels.push_back(p.panel);
    }
    for (const auto& [a, b] : built.parts[i].stitches)
      pattern.stitches.push_back({resolve(built.parts[i], a), resolve(built.parts[i], b)});
  }
  for (const auto& c : type.connections) {
    const Part& up = part_named(type, built, c.upstream);
    const Part& down = part_named(type, built, c.downstream);
    const Interface& a = interface_of(type, up, c.upstream, c.upstream_interface);
    const Interface& b = interface_of(type, down, c.downstream, c.downstream_interface);
    if (a.edges.size() != b.edges.size())
      throw DesignError(type.name + ": " + c.upstream + "." + c.upstream_interface + " has " +
                        std::to_string(a.edges.size()) + " edges, " + c.downstream + "." + c.downstream_interface +
                        " " + std::to_string(b.edges.size()));
    for (std::size_t k = 0; k < a.edges.size(); ++k)
      pattern.stitches.push_back({resolve(up, a.edges[k]), resolve(down, b.edges[k])});
  }
  for (const auto& s : pattern.stitches) {
    const double la = edge_length(*pattern.find(s.a.panel), s.a.edge);
    const double lb = edge_length(*pattern.find(s.b.panel), s.b.edge);
    if (std::abs(la - lb) > 1e-9 * std::max(la, lb))
      throw DesignError(type.name + ": stitched edges " + s.a.panel + "[" + std::to_string(s.a.edge) + "] (" +
                        std::to_string(la) + " cm) and " + s.b.panel + "[" + std::to_string(s.b.edge) + "] (" +
                        std::to_string(lb) + " cm) differ in length");
  }
  for (auto& p : pattern.panels) move_origin_to_corner(p);
  normalize_edge_loops(pattern);

  nlohmann::json params = nlohmann::json::object();
  for (const auto& [k, v] : design.values()) params[k] = v;
  pattern.extra_json = nlohmann::json{{"design", {{"type", type.name}, {"parameters", params}}}}.dump();
  validate(pattern, type.name);
  return pattern;
}

Pattern sample_pattern(const GarmentType& type, std::uint64_t seed, const Landmarks& landmarks) {
  return build_pattern(type, sample_design(type, seed), landmarks, type.name + "_" + std::to_string(seed));
}

}  // namespace nt::synth
