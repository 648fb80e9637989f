// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading the pipeline YAML into ConfigValues that keep their file positions.

#include "pipeline/config_value.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace nt {

// Parse YAML text; `file` names it in errors, relative paths resolve against `base_dir`.
// Syntax errors throw ConfigError at the position yaml-cpp reports.
ConfigValue parse_yaml(const std::string& text, const std::string& file, const std::string& base_dir);

// Read and parse a YAML file; a missing or unreadable file throws ConfigError naming it.
ConfigValue read_yaml(const std::filesystem::path& file);

// `v` itself when it is of `kind`; else ConfigError at it: "<what>: expected a map, got a list".
const ConfigValue& expect(const ConfigValue& v, ConfigValue::Kind kind, const std::string& what);

// ConfigError at the first key of `map` not in `known`: "unknown key "x" in
// <where_text>; did you mean "y"?" (or the known keys when none is near).
void check_keys(const ConfigValue& map, const std::vector<std::string>& known, const std::string& where_text);

}  // namespace nt
