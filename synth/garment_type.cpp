// SPDX-License-Identifier: BSD-3-Clause
// Reading garment type files with the YAML layer every config file is read
// with (pipeline/config.hpp): every problem is reported as
// "<file>:<line>:<column>: ..." with what would be right, and an unknown name
// with the nearest known one.
#include "synth/garment_type.hpp"
#include "garment/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "pipeline/config.hpp"
#include "pipeline/suggest.hpp"
#include "synth/component.hpp"

namespace nt::synth {
namespace {

using Kind = ConfigValue::Kind;

[[noreturn]] void fail(const SourceLocation& at, const std::string& what) { throw GarmentTypeError(at, "", "", what); }
[[noreturn]] void fail(const ConfigValue& at, const std::string& what) { fail(at.where, what); }

// " (did you mean 'x'?)" when one of `known` is near `word`, else " (known: a, b)".
std::string hint(const std::string& word, const std::vector<std::string>& known) {
  const std::string near = nearest(word, known);
  return near.empty() ? " (known: " + join(known) + ")" : " (did you mean '" + near + "'?)";
}

std::string scalar(const ConfigValue& v, const std::string& what) {
  if (v.kind != Kind::Scalar) fail(v, what + " must be a single value, not a " + v.kind_name());
  return v.scalar;
}

double number(const ConfigValue& v, const std::string& what) {
  const std::string s = v.kind == Kind::Scalar ? v.scalar : std::string("a ") + v.kind_name();
  char* end = nullptr;
  const double x = v.kind == Kind::Scalar ? std::strtod(s.c_str(), &end) : 0;
  if (v.kind != Kind::Scalar || s.empty() || end != s.c_str() + s.size() || !std::isfinite(x))
    fail(v, what + " must be a finite number, not '" + s + "'");
  return x;
}

ParamRange range(const ConfigValue& v, const std::string& what) {
  if (v.kind == Kind::Scalar) {
    const double x = number(v, what);
    return {x, x};
  }
  if (v.kind != Kind::List || v.items.size() != 2) fail(v, what + " must be a number or a range [min, max]");
  ParamRange r{number(v.items[0], what + " min"), number(v.items[1], what + " max")};
  if (!(r.min <= r.max))
    fail(v, what + ": the range [" + std::to_string(r.min) + ", " + std::to_string(r.max) + "] has min > max");
  return r;
}

const ComponentKind& kind_named(const ConfigValue& v) {
  const std::string name = scalar(v, "'component'");
  const std::vector<std::string> known = component_kind_names();
  if (std::find(known.begin(), known.end(), name) == known.end())
    fail(v, "unknown component '" + name + "'" + hint(name, known));
  return component_kind(name);
}

void read_options(const ConfigValue& options, const ComponentKind& kind, ComponentSpec& spec) {
  if (options.kind != Kind::Map) fail(options, "'options' of " + spec.name + " must be a map");
  std::vector<std::string> names;
  for (const auto& [option, values] : kind.options) names.push_back(option);
  for (const auto& f : options.fields) {
    const auto allowed = kind.options.find(f.key);
    if (allowed == kind.options.end())
      fail(f.key_where, spec.kind + " has no option '" + f.key + "'" + hint(f.key, names));
    const std::string value = scalar(f.value, "option '" + f.key + "'");
    const std::vector<std::string>& values = allowed->second;
    if (std::find(values.begin(), values.end(), value) == values.end()) {
      const std::string near = nearest(value, values);
      fail(f.value, spec.kind + " option '" + f.key + "' is '" + value + "', expected one of: " + join(values) +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    spec.options[f.key] = value;
  }
}

void read_params(const ConfigValue& params, const ComponentKind& kind, ComponentSpec& spec) {
  if (params.kind != Kind::Map) fail(params, "'params' of " + spec.name + " must be a map");
  std::vector<std::string> names = kind.params;
  for (const auto& [p, d] : kind.optional_params) names.push_back(p);
  for (const auto& c : kind.params_for_option) names.insert(names.end(), c.params.begin(), c.params.end());
  for (const auto& f : params.fields) {
    const std::string& key = f.key;
    bool known = std::count(kind.params.begin(), kind.params.end(), key) > 0 || kind.optional_params.count(key) > 0;
    for (const auto& c : kind.params_for_option)
      if (std::count(c.params.begin(), c.params.end(), key)) {
        if (spec.options.at(c.option) != c.value)
          fail(f.key_where, spec.kind + " parameter '" + key + "' is only used with " + c.option + ": " + c.value);
        known = true;
      }
    if (!known) fail(f.key_where, spec.kind + " has no parameter '" + key + "'" + hint(key, names));
    spec.params.emplace_back(key, range(f.value, "parameter '" + key + "'"));
  }
}

ComponentSpec component(const ConfigValue& v) {
  if (v.kind != Kind::Map) fail(v, "a component must be a map with 'component', 'options' and 'params'");
  check_keys(v, {"name", "component", "options", "params"}, "a component");
  const ConfigValue* kind_value = v.get("component");
  if (!kind_value) fail(v, "component without 'component: <kind>'");
  const ComponentKind& kind = kind_named(*kind_value);
  ComponentSpec spec;
  spec.where = v.where;
  spec.kind = kind.name;
  spec.name = v.get("name") ? scalar(*v.get("name"), "'name'") : spec.kind;
  for (const auto& [option, values] : kind.options) spec.options[option] = values.front();
  if (const ConfigValue* options = v.get("options")) read_options(*options, kind, spec);
  if (const ConfigValue* params = v.get("params")) read_params(*params, kind, spec);
  auto given = [&](const std::string& p) {
    return std::any_of(spec.params.begin(), spec.params.end(), [&](const auto& kv) { return kv.first == p; });
  };
  for (const auto& p : kind.params)
    if (!given(p)) fail(v, spec.name + " (" + spec.kind + ") lacks the parameter '" + p + "'");
  for (const auto& c : kind.params_for_option)
    if (spec.options.at(c.option) == c.value)
      for (const auto& p : c.params)
        if (!given(p))
          fail(v, spec.name + " (" + spec.kind + ") lacks the parameter '" + p + "' (needed with " + c.option + ": " +
                      c.value + ")");
  return spec;
}

std::pair<std::string, std::string> end(const ConfigValue& v) {
  const std::string s = scalar(v, "a connection end");
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size())
    fail(v, "connection end '" + s + "' must be <component>.<interface>");
  return {s.substr(0, dot), s.substr(dot + 1)};
}

Connection connection(const ConfigValue& v) {
  if (v.kind != Kind::List || v.items.size() != 2)
    fail(v, "a connection must be [upstream.interface, downstream.interface]");
  Connection c;
  c.where = v.where;
  std::tie(c.upstream, c.upstream_interface) = end(v.items[0]);
  std::tie(c.downstream, c.downstream_interface) = end(v.items[1]);
  return c;
}

void check_connections(GarmentType& type) {
  std::vector<std::string> names;
  for (const auto& spec : type.components) names.push_back(spec.name);
  auto index_of = [&](const Connection& c, const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) fail(c.where, "no component named '" + name + "'" + hint(name, names));
    return int(it - names.begin());
  };
  std::set<std::string> used;
  for (const Connection& c : type.connections) {
    const int up = index_of(c, c.upstream), down = index_of(c, c.downstream);
    if (up >= down)
      fail(c.where, "'" + c.upstream + "' must be listed before '" + c.downstream +
                        "' (the first end of a connection is built first)");
    const ComponentSpec& a = type.components[up];
    const ComponentSpec& b = type.components[down];
    const std::string la = component_kind(a.kind).layout(c.upstream_interface, a.options);
    const std::string lb = component_kind(b.kind).layout(c.downstream_interface, b.options);
    if (la.empty()) fail(c.where, a.name + " has no interface '" + c.upstream_interface + "' with its options");
    if (lb.empty()) fail(c.where, b.name + " has no interface '" + c.downstream_interface + "' with its options");
    if (la != lb)
      fail(c.where, c.upstream + "." + c.upstream_interface + " (" + la + ") cannot connect to " + c.downstream + "." +
                        c.downstream_interface + " (" + lb + "): the layouts differ");
    for (const auto& e : {c.upstream + "." + c.upstream_interface, c.downstream + "." + c.downstream_interface})
      if (!used.insert(e).second) fail(c.where, "interface " + e + " is connected twice");
  }
  for (const auto& spec : type.components)
    for (const auto& iface : component_kind(spec.kind).needs_partner)
      if (!used.count(spec.name + "." + iface))
        fail(spec.where, spec.name + " needs its interface '" + iface + "' connected to a component listed before it");
}

GarmentType garment_type(const ConfigValue& root, const std::string& source) {
  if (root.kind != Kind::Map) fail(root, "a garment type must be a map with name, components");
  check_keys(root, {"name", "split", "components", "connect"}, "a garment type");
  GarmentType type;
  type.source = source;
  if (!root.get("name")) fail(root, "missing 'name'");
  type.name = scalar(*root.get("name"), "'name'");
  type.split = root.get("split") ? scalar(*root.get("split"), "'split'") : "seen";
  if (type.split != "seen" && type.split != "unseen")
    fail(*root.get("split"), "'split' is '" + type.split + "', expected seen or unseen");
  const ConfigValue* components = root.get("components");
  if (!components || components->kind != Kind::List || components->items.empty())
    fail(components ? *components : root, "'components' must be a non-empty list");
  for (const auto& c : components->items) {
    ComponentSpec spec = component(c);
    for (const auto& other : type.components)
      if (other.name == spec.name) fail(c, "two components named '" + spec.name + "' (give one a 'name')");
    type.components.push_back(std::move(spec));
  }
  if (const ConfigValue* connect = root.get("connect")) {
    if (connect->kind != Kind::List)
      fail(*connect, "'connect' must be a list of [upstream.interface, downstream.interface]");
    for (const auto& pair : connect->items) type.connections.push_back(connection(pair));
  }
  check_connections(type);
  return type;
}

}  // namespace

GarmentType parse_garment_type(const std::string& yaml_text, const std::string& source) {
  try {
    return garment_type(parse_yaml(yaml_text, source, ""), source);
  } catch (const GarmentTypeError&) {
    throw;
  } catch (const ConfigError& e) {  // syntax, aliases, duplicate and unknown keys
    throw GarmentTypeError(e.where(), e.stage(), e.option(), e.message());
  }
}

GarmentType load_garment_type(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GarmentTypeError({file.string()}, "", "", "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  GarmentType type = parse_garment_type(text.str(), file.string());
  if (type.name != file.stem().string())
    throw GarmentTypeError({file.string(), 1, 1}, "", "",
                           "the type is named '" + type.name + "' but the file '" + file.filename().string() +
                               "'; name the file <name>.yaml");
  return type;
}

std::vector<GarmentType> load_garment_types(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<GarmentType> types;
  for (const auto& f : files) types.push_back(load_garment_type(f));
  return types;
}

}  // namespace nt::synth
