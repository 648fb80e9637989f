// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Garment components: parametric pieces of a garment (bodice, sleeves, hood,
// skirt, waistband, pants), each making its panels placed around the body,
// the stitches inside it, and named interfaces where another component attaches.
//
// An interface is an ordered list of edges with a layout name that says what
// each position means; two interfaces connect only when their layouts are the
// same, position i to position i:
//   front_back   [front, back]                                  (waist seams)
//   quarters     [front right, front left, back left, back right] (pants waist)
//   arm_halves   [left front, left back, right front, right back] (armholes)
//   neck_halves  [left front, left back, right front, right back] (hood neckline)
// A component built after its partner (downstream) receives the partner's
// edge lengths in a Seam and makes its own edges exactly as long, so stitched
// edges match by construction.
//
//   const ComponentKind& skirt = component_kind("skirt");
//   ComponentInput in{landmarks, design, "skirt", {{"panels", "4"}}, {}};
//   Part part = skirt.build(in);

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "synth/design.hpp"
#include "synth/design_panel.hpp"
#include "synth/landmarks.hpp"

namespace nt::synth {

struct EdgeName {
  std::string panel;
  std::string edge;
};

struct Interface {
  std::string layout;
  std::vector<EdgeName> edges;
};

struct Part {
  std::vector<NamedPanel> panels;
  std::vector<std::pair<EdgeName, EdgeName>> stitches;
  std::map<std::string, Interface> interfaces;

  const NamedPanel& panel(const std::string& name) const;  // DesignError if absent
};

// What a downstream component is attached to: the partner interface's edge
// lengths (cm, in layout order) and the world height of the seam.
struct Seam {
  std::vector<double> lengths_cm;
  double height_cm = 0;
};

struct ComponentInput {
  const Landmarks& landmarks;
  const Design& design;
  std::string name;                            // instance name, prefix of its parameters
  std::map<std::string, std::string> options;  // validated against the kind's
  std::map<std::string, Seam> seams;           // interface name -> partner, for attached interfaces

  double param(const std::string& p) const { return design.at(name + "." + p); }
  double param_or(const std::string& p, double fallback) const;
  const std::string& option(const std::string& o) const;  // DesignError if unset
  const Seam* seam(const std::string& iface) const;
};

struct ComponentKind {
  std::string name;
  std::string summary;
  std::vector<std::string> params;                // required
  std::map<std::string, double> optional_params;  // with their defaults
  // Parameters required only under one option value.
  struct ParamsForOption {
    std::string option, value;
    std::vector<std::string> params;
  };
  std::vector<ParamsForOption> params_for_option;
  std::map<std::string, std::vector<std::string>> options;  // allowed values; the first is the default
  // The layout of an interface under the given options; "" when the
  // component has no such interface then.
  std::function<std::string(const std::string& iface, const std::map<std::string, std::string>& options)> layout;
  // Interfaces that must be attached to a partner built earlier.
  std::vector<std::string> needs_partner;
  std::function<Part(const ComponentInput&)> build;
};

// The registered kinds, by name; DesignError listing them for an unknown name.
const ComponentKind& component_kind(const std::string& name);
std::vector<std::string> component_kind_names();

// Each component file defines one kind.
ComponentKind bodice_kind();
ComponentKind sleeves_kind();
ComponentKind hood_kind();
ComponentKind skirt_kind();
ComponentKind waistband_kind();
ComponentKind pants_kind();

// Offset of flat panels from the body surface in the initial layout, cm.
constexpr double kLayoutGapCm = 3.0;

}  // namespace nt::synth
