// SPDX-License-Identifier: BSD-3-Clause
// Reading garment type files: every problem is reported as "<file>:<line>: ..."
// with what would be right.
#include "synth/garment_type.hpp"
#include "garment/text.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "synth/component.hpp"

namespace nt::synth {
namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const int line = at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw GarmentTypeError(source_ + ":" + std::to_string(line) + ": " + what);
  }
  int line(const YAML::Node& n) const { return n.Mark().line + 1; }

  std::string scalar(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a single value");
    return n.Scalar();
  }
  double number(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, what + " must be a number, not '" + (n.IsScalar() ? n.Scalar() : std::string("a list or map")) + "'");
    }
  }
  void known_keys(const YAML::Node& map, const std::set<std::string>& keys, const std::string& where) const {
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (keys.count(key)) continue;
      fail(kv.first, "unknown key '" + key + "' in " + where + " (known: " + join(keys) + ")");
    }
  }

  ParamRange range(const YAML::Node& n, const std::string& what) const {
    if (n.IsScalar()) {
      const double v = number(n, what);
      return {v, v};
    }
    if (!n.IsSequence() || n.size() != 2) fail(n, what + " must be a number or a range [min, max]");
    ParamRange r{number(n[0], what + " min"), number(n[1], what + " max")};
    if (!(r.min <= r.max))
      fail(n, what + ": the range [" + std::to_string(r.min) + ", " + std::to_string(r.max) + "] has min > max");
    return r;
  }

  ComponentSpec component(const YAML::Node& n) const {
    if (!n.IsMap()) fail(n, "a component must be a map with 'component', 'options' and 'params'");
    known_keys(n, {"name", "component", "options", "params"}, "a component");
    if (!n["component"]) fail(n, "component without 'component: <kind>'");
    ComponentSpec spec;
    spec.line = line(n);
    spec.kind = scalar(n["component"], "'component'");
    const ComponentKind* kind = nullptr;
    try {
      kind = &component_kind(spec.kind);
    } catch (const DesignError& e) {
      fail(n["component"], e.what());
    }
    spec.name = n["name"] ? scalar(n["name"], "'name'") : spec.kind;
    for (const auto& [option, values] : kind->options) spec.options[option] = values.front();
    if (const YAML::Node options = n["options"]) {
      if (!options.IsMap()) fail(options, "'options' of " + spec.name + " must be a map");
      for (const auto& kv : options) {
        const std::string key = kv.first.as<std::string>();
        auto allowed = kind->options.find(key);
        if (allowed == kind->options.end()) fail(kv.first, spec.kind + " has no option '" + key + "'");
        const std::string value = scalar(kv.second, "option '" + key + "'");
        const auto& vs = allowed->second;
        if (std::find(vs.begin(), vs.end(), value) == vs.end()) {
          fail(kv.second, spec.kind + " option '" + key + "' is '" + value + "', expected one of: " + join(vs));
        }
        spec.options[key] = value;
      }
    }
    const YAML::Node params = n["params"];
    if (params && !params.IsMap()) fail(params, "'params' of " + spec.name + " must be a map");
    std::set<std::string> seen;
    if (params) {
      for (const auto& kv : params) {
        const std::string key = kv.first.as<std::string>();
        bool known =
            std::count(kind->params.begin(), kind->params.end(), key) > 0 || kind->optional_params.count(key) > 0;
        for (const auto& c : kind->params_for_option)
          if (std::count(c.params.begin(), c.params.end(), key)) {
            if (spec.options.at(c.option) != c.value)
              fail(kv.first, spec.kind + " parameter '" + key + "' is only used with " + c.option + ": " + c.value);
            known = true;
          }
        if (!known) {
          std::vector<std::string> names = kind->params;
          for (const auto& [p, d] : kind->optional_params) names.push_back(p);
          fail(kv.first, spec.kind + " has no parameter '" + key + "' (known: " + join(names) + ")");
        }
        if (!seen.insert(key).second) fail(kv.first, "parameter '" + key + "' given twice");
        spec.params.emplace_back(key, range(kv.second, "parameter '" + key + "'"));
      }
    }
    for (const auto& p : kind->params)
      if (!seen.count(p)) fail(n, spec.name + " (" + spec.kind + ") lacks the parameter '" + p + "'");
    for (const auto& c : kind->params_for_option)
      if (spec.options.at(c.option) == c.value)
        for (const auto& p : c.params)
          if (!seen.count(p))
            fail(n, spec.name + " (" + spec.kind + ") lacks the parameter '" + p + "' (needed with " + c.option + ": " +
                        c.value + ")");
    return spec;
  }

  std::pair<std::string, std::string> end(const YAML::Node& n) const {
    const std::string s = scalar(n, "a connection end");
    const auto dot = s.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == s.size())
      fail(n, "connection end '" + s + "' must be <component>.<interface>");
    return {s.substr(0, dot), s.substr(dot + 1)};
  }

 private:
  std::string source_;
};

void check_connections(const Reader& r, const YAML::Node& connect, GarmentType& type) {
  auto index_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < type.components.size(); ++i)
      if (type.components[i].name == name) return static_cast<int>(i);
    return -1;
  };
  std::set<std::string> used;
  for (std::size_t i = 0; i < type.connections.size(); ++i) {
    const Connection& c = type.connections[i];
    const YAML::Node at = connect[i];
    const int up = index_of(c.upstream), down = index_of(c.downstream);
    if (up < 0) r.fail(at, "no component named '" + c.upstream + "'");
    if (down < 0) r.fail(at, "no component named '" + c.downstream + "'");
    if (up >= down)
      r.fail(at, "'" + c.upstream + "' must be listed before '" + c.downstream +
                     "' (the first end of a connection is built first)");
    const ComponentSpec& a = type.components[up];
    const ComponentSpec& b = type.components[down];
    const std::string la = component_kind(a.kind).layout(c.upstream_interface, a.options);
    const std::string lb = component_kind(b.kind).layout(c.downstream_interface, b.options);
    if (la.empty()) r.fail(at, a.name + " has no interface '" + c.upstream_interface + "' with its options");
    if (lb.empty()) r.fail(at, b.name + " has no interface '" + c.downstream_interface + "' with its options");
    if (la != lb)
      r.fail(at, c.upstream + "." + c.upstream_interface + " (" + la + ") cannot connect to " + c.downstream + "." +
                     c.downstream_interface + " (" + lb + "): the layouts differ");
    for (const auto& e : {c.upstream + "." + c.upstream_interface, c.downstream + "." + c.downstream_interface})
      if (!used.insert(e).second) r.fail(at, "interface " + e + " is connected twice");
  }
  for (const auto& spec : type.components)
    for (const auto& iface : component_kind(spec.kind).needs_partner)
      if (!used.count(spec.name + "." + iface))
        throw GarmentTypeError(type.source + ":" + std::to_string(spec.line) + ": " + spec.name +
                               " needs its interface '" + iface + "' connected to a component listed before it");
}

}  // namespace

GarmentType parse_garment_type(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw GarmentTypeError(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  Reader r(source);
  if (!root.IsMap()) throw GarmentTypeError(source + ":1: a garment type must be a map with name, components");
  r.known_keys(root, {"name", "split", "components", "connect"}, "a garment type");
  GarmentType type;
  type.source = source;
  if (!root["name"]) r.fail(root, "missing 'name'");
  type.name = r.scalar(root["name"], "'name'");
  type.split = root["split"] ? r.scalar(root["split"], "'split'") : "seen";
  if (type.split != "seen" && type.split != "unseen")
    r.fail(root["split"], "'split' is '" + type.split + "', expected seen or unseen");
  const YAML::Node components = root["components"];
  if (!components || !components.IsSequence() || components.size() == 0)
    r.fail(components ? components : root, "'components' must be a non-empty list");
  for (const auto& c : components) {
    ComponentSpec spec = r.component(c);
    for (const auto& other : type.components)
      if (other.name == spec.name) r.fail(c, "two components named '" + spec.name + "' (give one a 'name')");
    type.components.push_back(std::move(spec));
  }
  const YAML::Node connect = root["connect"];
  if (connect) {
    if (!connect.IsSequence())
      r.fail(connect, "'connect' must be a list of [upstream.interface, downstream.interface]");
    for (const auto& pair : connect) {
      if (!pair.IsSequence() || pair.size() != 2)
        r.fail(pair, "a connection must be [upstream.interface, downstream.interface]");
      Connection c;
      c.line = r.line(pair);
      std::tie(c.upstream, c.upstream_interface) = r.end(pair[0]);
      std::tie(c.downstream, c.downstream_interface) = r.end(pair[1]);
      type.connections.push_back(c);
    }
  }
  check_connections(r, connect, type);
  return type;
}

GarmentType load_garment_type(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GarmentTypeError(file.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  GarmentType type = parse_garment_type(text.str(), file.string());
  if (type.name != file.stem().string())
    throw GarmentTypeError(file.string() + ":1: the type is named '" + type.name + "' but the file '" +
                           file.filename().string() + "'; name the file <name>.yaml");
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
