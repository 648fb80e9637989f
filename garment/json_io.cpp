// SPDX-License-Identifier: BSD-3-Clause
#include "garment/json_io.hpp"
#include "garment/text.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace nt::json_io {
namespace {

std::string scalar_text(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string one_line(const Json& value) {
  if (value.is_object()) {
    std::string out = "{";
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it != value.begin()) out += ", ";
      out += scalar_text(Json(it.key())) + ": " + one_line(it.value());
    }
    return out + "}";
  }
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + one_line(value[i]);
    return out + "]";
  }
  return scalar_text(value);
}

void format_into(const Json& value, std::size_t indent, std::string& out) {
  std::string line = one_line(value);
  if (!value.is_structured() || value.empty() || indent + line.size() <= 100) {
    out += line;
    return;
  }
  const std::string inner(indent + 2, ' ');
  out += value.is_object() ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = value.begin(); it != value.end(); ++it, ++i) {
    out += inner;
    if (value.is_object()) out += scalar_text(Json(it.key())) + ": ";
    format_into(it.value(), indent + 2, out);
    out += i + 1 < value.size() ? ",\n" : "\n";
  }
  out += std::string(indent, ' ') + (value.is_object() ? "}" : "]");
}

std::string type_name(const Json& value) {
  if (value.is_number_integer()) return "integer";
  if (value.is_number()) return "number";
  return value.type_name();
}

}  // namespace

Json parse(const std::string& text, const std::string& source, Raise raise) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    const std::size_t offset = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line L, column C: <why>".
    std::string why = e.what();
    const std::size_t at = why.find("column ");
    const std::size_t colon = at == std::string::npos ? at : why.find(": ", at);
    if (colon != std::string::npos) why = why.substr(colon + 2);
    raise(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": JSON syntax error (byte " +
          std::to_string(offset) + "): " + why);
    throw std::logic_error("json_io::parse: raise returned");
  } catch (const Json::out_of_range& e) {
    // A number too large for a double (nlohmann: "number overflow parsing '1e999'").
    std::string why = e.what();
    const std::size_t at = why.find("] ");
    raise(source + ": " + (at == std::string::npos ? why : why.substr(at + 2)) + " (a number out of range)");
    throw std::logic_error("json_io::parse: raise returned");
  }
}

std::string format(const Json& value) {
  std::string out;
  format_into(value, 0, out);
  return out + "\n";
}

Json unknown_members(const Json& object, std::initializer_list<const char*> known) {
  Json unknown = Json::object();
  for (auto it = object.begin(); it != object.end(); ++it)
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return it.key() == k; }))
      unknown[it.key()] = it.value();
  return unknown;
}

void merge_object_text(Json& object, const std::string& text, const std::string& what, Raise raise) {
  if (text.empty()) return;
  Json extra;
  try {
    extra = Json::parse(text);
  } catch (const Json::exception& e) {
    raise(what + ": not valid JSON: " + e.what());
  }
  if (!extra.is_object()) raise(what + ": must hold a JSON object, holds " + extra.type_name());
  for (auto it = extra.begin(); it != extra.end(); ++it) {
    if (object.contains(it.key())) raise(what + ": key '" + it.key() + "' is not extra, it is written from the model");
    object[it.key()] = it.value();
  }
}

Cursor::Cursor(const Json& value, std::string source, std::string path, Raise raise)
    : value_(&value), source_(std::move(source)), path_(std::move(path)), raise_(raise) {}

void Cursor::fail(const std::string& what) const {
  raise_(source_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
  throw std::logic_error("json_io::Cursor::fail: raise returned");
}

std::string Cursor::kind() const { return type_name(*value_); }

void Cursor::require_object() const {
  if (!value_->is_object()) fail("expected an object, got " + kind());
}

bool Cursor::has(const std::string& key) const {
  require_object();
  return value_->contains(key);
}

Cursor Cursor::member(const std::string& key) const {
  if (!has(key)) fail("missing key '" + key + "'");
  return Cursor(value_->at(key), source_, path_.empty() ? key : path_ + "." + key, raise_);
}

std::vector<std::string> Cursor::keys() const {
  require_object();
  std::vector<std::string> keys;
  for (auto it = value_->begin(); it != value_->end(); ++it) keys.push_back(it.key());
  return keys;
}

void Cursor::reject_unknown(std::initializer_list<const char*> known) const {
  const Json unknown = unknown_members(*value_, known);
  if (unknown.empty()) return;
  fail("unknown key '" + unknown.begin().key() + "' (expected " + join(known) + ")");
}

std::size_t Cursor::size() const {
  if (!value_->is_array()) fail("expected an array, got " + kind());
  return value_->size();
}

Cursor Cursor::element(std::size_t index) const {
  if (index >= size()) fail("has no element " + std::to_string(index));
  return Cursor((*value_)[index], source_, path_ + "[" + std::to_string(index) + "]", raise_);
}

double Cursor::number() const {
  if (!value_->is_number()) fail("expected a number, got " + kind());
  return value_->get<double>();
}

int Cursor::integer() const {
  if (!value_->is_number_integer()) fail("expected an integer, got " + kind());
  if (value_->is_number_unsigned()) {
    const auto v = value_->get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      fail("integer " + value_->dump() + " is too large");
    return static_cast<int>(v);
  }
  const auto v = value_->get<std::int64_t>();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail("integer " + value_->dump() + " is out of range");
  return static_cast<int>(v);
}

bool Cursor::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + kind());
  return value_->get<bool>();
}

std::string Cursor::string() const {
  if (!value_->is_string()) fail("expected a string, got " + kind());
  return value_->get<std::string>();
}

std::vector<std::string> Cursor::strings() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(element(i).string());
  return out;
}

Eigen::VectorXd Cursor::numbers(std::size_t count) const {
  if (size() != count)
    fail("expected " + std::to_string(count) + " numbers, got " + std::to_string(size()) + " values");
  Eigen::VectorXd out(static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) out[static_cast<Eigen::Index>(i)] = element(i).number();
  return out;
}

}  // namespace nt::json_io
