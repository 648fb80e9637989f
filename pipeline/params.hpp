// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Typed stage options. A stage declares each option once, bound to a member,
// with its default, help text and bounds; the framework converts the YAML value,
// checks it, and reports mistakes at the file position they came from.
//
//   void declare(Params& p) override {
//     p.add("sigma", &sigma_cm_, 0.5, "Standard deviation of the noise, cm").min(0);
//     p.add_choice("method", &method_, "area", {"area", "random", "fps"}, "How to sample");
//   }

#include "pipeline/config_value.hpp"

#include <filesystem>
#include <deque>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace nt {

class Option {
 public:
  using Target = std::variant<bool*, int*, double*, std::string*, std::filesystem::path*, std::vector<int>*,
                              std::vector<double>*, std::vector<std::string>*, std::vector<std::filesystem::path>*>;

  Option(std::string name, Target target, std::string help);

  Option& min(double lower);  // numbers and every list element
  Option& max(double upper);
  Option& range(double lower, double upper) { return min(lower).max(upper); }
  Option& choices(std::vector<std::string> allowed);  // strings and string lists
  Option& must_exist();                               // paths: checked when assigned
  Option& length(size_t exact);                       // lists: exact element count
  // Every stage of a pipeline with an option of this agreement key must give
  // it the same value (paths: the same file or folder); `validate` refuses a
  // pipeline where two differ. The nn stages share "model" this way.
  Option& agree(std::string key);

  const std::string& name() const { return name_; }
  const std::string& help() const { return help_; }
  std::string type_name() const;     // "double", "list of int", "choice", ...
  std::string default_text() const;  // the default as YAML would write it
  std::string bounds_text() const;   // "[0, 10]", "one of: a, b", "" when unconstrained
  bool was_set() const { return set_; }
  const std::string& agreement_key() const { return agreement_key_; }
  std::string value_text() const;       // the current value as YAML would write it
  std::string agreement_value() const;  // what must be equal across stages (paths made canonical)

  // Convert `value` into the bound member; throws ConfigError naming `stage`.
  void assign(const ConfigValue& value, const std::string& stage);
  void record_default();  // remember the member's current value as the default

 private:
  std::string name_, help_;
  Target target_;
  std::optional<double> min_, max_;
  std::vector<std::string> choices_;
  std::optional<size_t> length_;
  bool must_exist_ = false;
  bool set_ = false;
  std::string default_text_;
  std::string agreement_key_;
};

class Params {
 public:
  Option& add(const std::string& name, bool* target, bool def, const std::string& help);
  Option& add(const std::string& name, int* target, int def, const std::string& help);
  Option& add(const std::string& name, double* target, double def, const std::string& help);
  Option& add(const std::string& name, std::string* target, const std::string& def, const std::string& help);
  Option& add(const std::string& name, std::filesystem::path* target, const std::filesystem::path& def,
              const std::string& help);
  Option& add(const std::string& name, std::vector<int>* target, std::vector<int> def, const std::string& help);
  Option& add(const std::string& name, std::vector<double>* target, std::vector<double> def, const std::string& help);
  Option& add(const std::string& name, std::vector<std::string>* target, std::vector<std::string> def,
              const std::string& help);
  Option& add(const std::string& name, std::vector<std::filesystem::path>* target,
              std::vector<std::filesystem::path> def, const std::string& help);
  Option& add_choice(const std::string& name, std::string* target, const std::string& def,
                     std::vector<std::string> allowed, const std::string& help);

  const std::deque<Option>& options() const { return options_; }
  Option* find(const std::string& name);
  std::vector<std::string> names() const;

  // Assign a map of option values (the `with:` block of a stage). Unknown names
  // are errors that suggest the nearest known option.
  void assign(const ConfigValue& with, const std::string& stage);
  void assign(const std::string& option, const ConfigValue& value, const std::string& stage,
              const SourceLocation& key_where);

 private:
  Option& push(Option option);
  std::deque<Option> options_;  // stable references for chained setters
};

}  // namespace nt
