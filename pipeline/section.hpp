// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A command's own section of its config file (train:, sweep:, dataset:), read
// with the same options and errors as a stage's `with:`. A ConfigError whose
// stage ends in ':' names the section: "file:line:col: train.epochs: ...".

#include "pipeline/config_value.hpp"
#include "pipeline/errors.hpp"
#include "pipeline/params.hpp"

#include <string>

namespace nt {

// A map assigned to the options `config.declare(params)` declares; errors
// name it `label` ("dataset.seen_split.test: ...").
template <class Config>
void assign_map(const ConfigValue& map, const std::string& label, Config& config, Params& params) {
  config.declare(params);
  params.assign(map, label + ":");
}

// The `key:` map of a command's config file (train:, sweep:, dataset:),
// assigned to the options `config.declare(params)` declares, as a stage's
// `with:` is (unknown names suggest the nearest); errors name the section
// ("train.epochs: ..."). Throws ConfigError where the map is missing.
template <class Config>
const ConfigValue& assign_section(const ConfigValue& root, const std::string& key, const std::string& what,
                                  Config& config, Params& params) {
  const ConfigValue* block = root.kind == ConfigValue::Kind::Map ? root.get(key) : nullptr;
  if (!block || block->kind != ConfigValue::Kind::Map)
    throw ConfigError(root.where, "", "", "no '" + key + ":' map of " + what);
  assign_map(*block, key, config, params);
  return *block;
}

}  // namespace nt
