// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Garment types: a garment as a combination of components with parameter
// ranges, read from configs/synth/types/<type>.yaml (format: configs/synth/README.md).
// A seed picks one design of the type; the design builds one sewing pattern.
//
//   GarmentType tee = load_garment_type("configs/synth/types/tee.yaml");
//   nt::Pattern pattern = sample_pattern(tee, /*seed=*/7, Landmarks{});

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "garment/pattern.hpp"
#include "pipeline/errors.hpp"
#include "synth/design.hpp"
#include "synth/landmarks.hpp"

namespace nt::synth {

// A type file that cannot be used: "<file>:<line>:<column>: <what is wrong>",
// as every config file's mistakes are reported.
class GarmentTypeError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

struct ComponentSpec {
  std::string name;                                        // instance name, unique in the type
  std::string kind;                                        // a registered ComponentKind
  std::map<std::string, std::string> options;              // every option of the kind, defaults filled in
  std::vector<std::pair<std::string, ParamRange>> params;  // in file order
  SourceLocation where;
};

struct Connection {
  std::string upstream, upstream_interface;      // built first; its edges set the lengths
  std::string downstream, downstream_interface;  // built after, to match
  SourceLocation where;
};

struct GarmentType {
  std::string name;
  std::string split;  // "seen" (training types) or "unseen" (test only)
  std::string source;
  std::vector<ComponentSpec> components;  // in build order
  std::vector<Connection> connections;
};

GarmentType load_garment_type(const std::filesystem::path& file);
GarmentType parse_garment_type(const std::string& yaml_text, const std::string& source);
// All <type>.yaml of a folder, sorted by name.
std::vector<GarmentType> load_garment_types(const std::filesystem::path& folder);

// The same seed gives the same design, on every platform.
Design sample_design(const GarmentType& type, std::uint64_t seed);

// Builds the components in order, connects them through their interfaces,
// moves each panel's origin to its bounding-box corner, normalizes the edge
// loops and validates. The pattern is named `name` and carries the design under
// the specification's top-level key "design". DesignError (naming the type)
// when the design cannot be built; stitched edges are checked to match within 1e-9.
Pattern build_pattern(const GarmentType& type, const Design& design, const Landmarks& landmarks,
                      const std::string& name);
Pattern sample_pattern(const GarmentType& type, std::uint64_t seed, const Landmarks& landmarks);

}  // namespace nt::synth
