// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading the pipeline YAML into ConfigValues that keep their file positions.

#include "pipeline/config_value.hpp"

#include <filesystem>
#include <string>

namespace nt {

// Parse YAML text; `file` names it in errors, relative paths resolve against `base_dir`.
// Syntax errors throw ConfigError at the position yaml-cpp reports.
ConfigValue parse_yaml(const std::string& text, const std::string& file, const std::string& base_dir);

// Read and parse a YAML file; a missing or unreadable file throws ConfigError naming it.
ConfigValue read_yaml(const std::filesystem::path& file);

}  // namespace nt
