// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/config.hpp"
#include "garment/text.hpp"
#include "pipeline/suggest.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

namespace nt {
namespace {

SourceLocation at(const YAML::Mark& mark, const std::string& file) {
  SourceLocation where{file, 0, 0};
  if (mark.line >= 0) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

// Aliases let a few lines of YAML stand for a cycle (`x: &a [*a]`) or for
// billions of values (nine levels of nine aliases); both are refused with the
// place where they start, before they exhaust the stack or the memory.
constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxValues = 100000;

struct Conversion {
  const std::string& file;
  const std::string& base_dir;
  std::vector<YAML::Node> open;  // the node being converted and its ancestors
  std::size_t values = 0;
};

ConfigValue convert(const YAML::Node& node, Conversion& c) {
  const std::string& file = c.file;
  for (const auto& ancestor : c.open)
    if (ancestor.is(node))
      throw ConfigError(at(node.Mark(), file), "", "", "an alias refers to a value that contains it (a cycle)");
  if (int(c.open.size()) >= kMaxDepth)
    throw ConfigError(at(node.Mark(), file), "", "",
                      "values nest more than " + std::to_string(kMaxDepth) + " levels deep");
  if (++c.values > kMaxValues)
    throw ConfigError(
        at(node.Mark(), file), "", "",
        "the file expands to more than " + std::to_string(kMaxValues) + " values (aliases repeating aliases?)");
  c.open.push_back(node);
  ConfigValue v;
  v.where = at(node.Mark(), file);
  v.base_dir = c.base_dir;
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      v.kind = ConfigValue::Kind::Scalar;
      v.scalar = node.Scalar();
      break;
    case YAML::NodeType::Sequence:
      v.kind = ConfigValue::Kind::List;
      for (const auto& item : node) v.items.push_back(convert(item, c));
      break;
    case YAML::NodeType::Map:
      v.kind = ConfigValue::Kind::Map;
      for (const auto& kv : node) {
        ConfigValue::Field field;
        field.key_where = at(kv.first.Mark(), file);
        if (!kv.first.IsScalar()) throw ConfigError(field.key_where, "", "", "a map key must be a plain name");
        field.key = kv.first.Scalar();
        for (const auto& earlier : v.fields)
          if (earlier.key == field.key)
            throw ConfigError(field.key_where, "", "",
                              "key \"" + field.key + "\" appears twice in the same map (first at line " +
                                  std::to_string(earlier.key_where.line) + ")");
        field.value = convert(kv.second, c);
        v.fields.push_back(std::move(field));
      }
      break;
    default:
      v.kind = ConfigValue::Kind::Null;
  }
  c.open.pop_back();
  return v;
}

}  // namespace

std::string SourceLocation::str() const {
  std::string s = file.empty() ? "<config>" : file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  return s;
}

ConfigError::ConfigError(const SourceLocation& where, const std::string& stage, const std::string& option,
                         const std::string& message)
    : std::runtime_error([&] {
        std::string s = where.str() + ": ";
        if (!stage.empty() && stage.back() == ':') {  // a command's section of the file: "train.epochs: ..."
          s += stage.substr(0, stage.size() - 1) + (option.empty() ? "" : "." + option) + ": ";
          return s + message;
        }
        if (!stage.empty()) s += "stage '" + stage + "'" + (option.empty() ? ": " : ", ");
        if (!option.empty()) s += "option '" + option + "': ";
        return s + message;
      }()),
      where_(where),
      stage_(stage),
      option_(option),
      message_(message) {}

const char* ConfigValue::kind_name() const {
  switch (kind) {
    case Kind::Scalar:
      return "value";
    case Kind::List:
      return "list";
    case Kind::Map:
      return "map";
    default:
      return "empty value";
  }
}

const ConfigValue* ConfigValue::get(const std::string& key) const {
  for (const auto& f : fields)
    if (f.key == key) return &f.value;
  return nullptr;
}

ConfigValue parse_yaml(const std::string& text, const std::string& file, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(at(e.mark, file), "", "", "YAML syntax error: " + e.msg);
  }
  Conversion conversion{file, base_dir, {}, 0};
  ConfigValue v = convert(root, conversion);
  if (v.where.line == 0) v.where = SourceLocation{file, 1, 1};
  return v;
}

ConfigValue read_yaml(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw ConfigError({file.string()}, "", "", "is a folder, expected a YAML file");
  if (!in) throw ConfigError({file.string()}, "", "", "cannot read the file (does it exist?)");
  std::stringstream text;
  text << in.rdbuf();
  const auto base = std::filesystem::absolute(file).parent_path().string();
  return parse_yaml(text.str(), file.string(), base);
}

const ConfigValue& expect(const ConfigValue& v, ConfigValue::Kind kind, const std::string& what) {
  if (v.kind != kind) {
    ConfigValue probe;
    probe.kind = kind;
    throw ConfigError(v.where, "", "", what + ": expected a " + probe.kind_name() + ", got a " + v.kind_name());
  }
  return v;
}

void check_keys(const ConfigValue& map, const std::vector<std::string>& known, const std::string& where_text) {
  for (const auto& f : map.fields) {
    if (std::find(known.begin(), known.end(), f.key) != known.end()) continue;
    std::string message = "unknown key \"" + f.key + "\" in " + where_text;
    const std::string near = nearest(f.key, known);
    message += near.empty() ? "; expected one of: " + join(known) : "; did you mean \"" + near + "\"?";
    throw ConfigError(f.key_where, "", "", message);
  }
}

}  // namespace nt
