// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private to garment/ (not installed: it exposes nlohmann-json). Reading JSON
// documents with errors that point at the offending spot, and writing them in
// a compact, diff-friendly layout.
//
//   Cursor root(doc, "spec.json", "", raise_pattern_error);
//   double u = root.member("properties").member("units_in_meter").number();
//   // throws "spec.json: properties.units_in_meter: expected a number, got string"

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

namespace nt::json_io {

using Json = nlohmann::ordered_json;                 // keeps the file's key order
using Raise = void (*)(const std::string& message);  // throws the caller's error type

// Syntax errors are raised as "source:LINE:COLUMN: JSON syntax error: ...".
Json parse(const std::string& text, const std::string& source, Raise raise);

// Indented layout; any value whose one-line form fits in 100 columns stays on one line.
std::string format(const Json& value);

// An object's members whose keys are not in `known`, in file order.
Json unknown_members(const Json& object, std::initializer_list<const char*> known);

// Merges JSON object text (as stored in Pattern::extra_*) into `object`;
// keys already present are an error (raised with `what` as the location).
void merge_object_text(Json& object, const std::string& text, const std::string& what, Raise raise);

class Cursor {
 public:
  Cursor(const Json& value, std::string source, std::string path, Raise raise);

  const Json& value() const { return *value_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;

  void require_object() const;
  bool has(const std::string& key) const;       // requires an object
  Cursor member(const std::string& key) const;  // a required member
  std::vector<std::string> keys() const;
  // Fails on the first member not in `known`, listing the known ones.
  void reject_unknown(std::initializer_list<const char*> known) const;

  std::size_t size() const;  // requires an array
  Cursor element(std::size_t index) const;

  double number() const;
  int integer() const;
  bool boolean() const;
  std::string string() const;
  std::vector<std::string> strings() const;          // array of strings
  Eigen::VectorXd numbers(std::size_t count) const;  // array of exactly `count` numbers

 private:
  std::string kind() const;
  const Json* value_;
  std::string source_;
  std::string path_;
  Raise raise_;
};

}  // namespace nt::json_io
