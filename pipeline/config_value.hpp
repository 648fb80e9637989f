// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A YAML value reduced to what options need (scalars, lists, maps) with the
// position it came from, so that option conversion never sees yaml-cpp.

#include "pipeline/errors.hpp"

#include <string>
#include <utility>
#include <vector>

namespace nt {

struct ConfigValue {
  struct Field;
  enum class Kind { Null, Scalar, List, Map };
  Kind kind = Kind::Null;
  std::string scalar;
  std::vector<ConfigValue> items;  // List
  std::vector<Field> fields;       // Map, in file order
  SourceLocation where;
  std::string base_dir;  // folder that relative paths in this value are relative to

  const char* kind_name() const;
  const ConfigValue* get(const std::string& key) const;  // Map field, or nullptr
};

struct ConfigValue::Field {
  std::string key;
  SourceLocation key_where;
  ConfigValue value;
};

}  // namespace nt
