// SPDX-License-Identifier: BSD-3-Clause
#include "synth/component.hpp"
#include "garment/text.hpp"

namespace nt::synth {

const NamedPanel& Part::panel(const std::string& name) const {
  for (const auto& p : panels)
    if (p.panel.name == name) return p;
  throw DesignError("component has no panel '" + name + "'");
}

double ComponentInput::param_or(const std::string& p, double fallback) const {
  const std::string full = name + "." + p;
  return design.has(full) ? design.at(full) : fallback;
}

const std::string& ComponentInput::option(const std::string& o) const {
  auto it = options.find(o);
  if (it == options.end()) throw DesignError("component '" + name + "': option '" + o + "' is not set");
  return it->second;
}

const Seam* ComponentInput::seam(const std::string& iface) const {
  auto it = seams.find(iface);
  return it == seams.end() ? nullptr : &it->second;
}

namespace {

const std::map<std::string, ComponentKind>& registry() {
  static const std::map<std::string, ComponentKind> kinds = [] {
    std::map<std::string, ComponentKind> m;
    for (auto make : {bodice_kind, sleeves_kind, hood_kind, skirt_kind, waistband_kind, pants_kind}) {
      ComponentKind k = make();
      m.emplace(k.name, std::move(k));
    }
    return m;
  }();
  return kinds;
}

}  // namespace

const ComponentKind& component_kind(const std::string& name) {
  auto it = registry().find(name);
  if (it != registry().end()) return it->second;
  throw DesignError("unknown component '" + name + "' (known: " + join(component_kind_names()) + ")");
}

std::vector<std::string> component_kind_names() {
  std::vector<std::string> names;
  for (const auto& [n, k] : registry()) names.push_back(n);
  return names;
}

}  // namespace nt::synth
