// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/params.hpp"
#include "garment/text.hpp"

#include "garment/file_status.hpp"
#include "pipeline/suggest.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace nt {
namespace {

std::string quote_text(const std::string& s) { return "\"" + s + "\""; }

std::string got(const ConfigValue& v) {
  if (v.kind == ConfigValue::Kind::Scalar) return quote_text(v.scalar);
  return std::string("a ") + v.kind_name();
}

[[noreturn]] void fail(const ConfigValue& v, const std::string& stage, const std::string& option,
                       const std::string& message) {
  throw ConfigError(v.where, stage, option, message);
}

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(15);
  s << x;
  return s.str();
}

struct Converter {
  const std::string& stage;
  const std::string& option;

  const std::string& scalar(const ConfigValue& v, const char* expected) const {
    if (v.kind != ConfigValue::Kind::Scalar)
      fail(v, stage, option, std::string("expected ") + expected + ", got " + got(v));
    return v.scalar;
  }

  bool to_bool(const ConfigValue& v) const {
    const std::string& s = scalar(v, "true or false");
    for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "on", "On", "1"})
      if (s == t) return true;
    for (const char* f : {"false", "False", "FALSE", "no", "No", "off", "Off", "0"})
      if (s == f) return false;
    fail(v, stage, option, "expected true or false, got " + got(v));
  }

  int to_int(const ConfigValue& v) const {
    const std::string& s = scalar(v, "a whole number");
    int out = 0;
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data() + (s.size() && s[0] == '+' ? 1 : 0), end, out);
    if (ec == std::errc::result_out_of_range) fail(v, stage, option, "whole number " + s + " is out of range");
    if (ec != std::errc() || ptr != end || s.empty()) fail(v, stage, option, "expected a whole number, got " + got(v));
    return out;
  }

  double to_double(const ConfigValue& v) const {
    const std::string& s = scalar(v, "a number");
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) fail(v, stage, option, "expected a number, got " + got(v));
    if (!std::isfinite(x)) fail(v, stage, option, "expected a finite number, got " + got(v));
    return x;
  }

  std::string to_string(const ConfigValue& v) const { return scalar(v, "a string"); }

  std::filesystem::path to_path(const ConfigValue& v) const {
    const std::string& s = scalar(v, "a path");
    if (s.empty()) return {};
    std::filesystem::path p(s);
    if (p.is_relative() && !v.base_dir.empty()) p = std::filesystem::path(v.base_dir) / p;
    return p.lexically_normal();
  }

  template <class T, class F>
  std::vector<T> to_list(const ConfigValue& v, F element) const {
    std::vector<T> out;
    if (v.kind == ConfigValue::Kind::Null) return out;
    if (v.kind == ConfigValue::Kind::Scalar) {  // a single value stands for a list of one
      out.push_back(element(v));
      return out;
    }
    if (v.kind != ConfigValue::Kind::List) fail(v, stage, option, std::string("expected a list, got ") + got(v));
    for (const auto& item : v.items) out.push_back(element(item));
    return out;
  }
};

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

template <class T, class F>
std::string list_text(const std::vector<T>& xs, F f) {
  std::vector<std::string> parts;
  for (const auto& x : xs) parts.push_back(f(x));
  return "[" + join(parts, ", ") + "]";
}

}  // namespace

Option::Option(std::string name, Target target, std::string help)
    : name_(std::move(name)), help_(std::move(help)), target_(target) {}

Option& Option::min(double lower) {
  min_ = lower;
  return *this;
}
Option& Option::max(double upper) {
  max_ = upper;
  return *this;
}
Option& Option::choices(std::vector<std::string> allowed) {
  choices_ = std::move(allowed);
  return *this;
}
Option& Option::must_exist() {
  must_exist_ = true;
  return *this;
}
Option& Option::length(size_t exact) {
  length_ = exact;
  return *this;
}
Option& Option::agree(std::string key) {
  agreement_key_ = std::move(key);
  return *this;
}

std::string Option::type_name() const {
  const bool choice = !choices_.empty();
  return std::visit(
      Overloaded{
          [](bool*) -> std::string { return "bool"; },
          [](int*) -> std::string { return "int"; },
          [](double*) -> std::string { return "double"; },
          [&](std::string*) -> std::string { return choice ? "choice" : "string"; },
          [](std::filesystem::path*) -> std::string { return "path"; },
          [](std::vector<int>*) -> std::string { return "list of int"; },
          [](std::vector<double>*) -> std::string { return "list of double"; },
          [&](std::vector<std::string>*) -> std::string { return choice ? "list of choice" : "list of string"; },
          [](std::vector<std::filesystem::path>*) -> std::string { return "list of path"; },
      },
      target_);
}

void Option::record_default() { default_text_ = value_text(); }

std::string Option::value_text() const {
  return std::visit(Overloaded{
                        [](bool* b) -> std::string { return *b ? "true" : "false"; },
                        [](int* i) -> std::string { return std::to_string(*i); },
                        [](double* d) -> std::string { return format_number(*d); },
                        [](std::string* s) -> std::string { return quote_text(*s); },
                        [](std::filesystem::path* p) -> std::string { return quote_text(p->string()); },
                        [](std::vector<int>* v) -> std::string {
                          return list_text(*v, [](int i) -> std::string { return std::to_string(i); });
                        },
                        [](std::vector<double>* v) -> std::string { return list_text(*v, format_number); },
                        [](std::vector<std::string>* v) -> std::string { return list_text(*v, quote_text); },
                        [](std::vector<std::filesystem::path>* v) -> std::string {
                          return list_text(
                              *v, [](const std::filesystem::path& p) -> std::string { return quote_text(p.string()); });
                        },
                    },
                    target_);
}

std::string Option::agreement_value() const {
  if (auto* const* p = std::get_if<std::filesystem::path*>(&target_)) {
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(**p, ec);
    return quote_text((ec ? (*p)->lexically_normal() : canonical).string());
  }
  return value_text();
}

std::string Option::default_text() const { return default_text_; }

std::string Option::bounds_text() const {
  if (!choices_.empty()) return "one of: " + join(choices_, ", ");
  if (min_ && max_) return "[" + format_number(*min_) + ", " + format_number(*max_) + "]";
  if (min_) return ">= " + format_number(*min_);
  if (max_) return "<= " + format_number(*max_);
  return "";
}

void Option::assign(const ConfigValue& value, const std::string& stage) {
  Converter c{stage, name_};
  auto check_number = [&](const ConfigValue& v, double x) {
    if ((min_ && x < *min_) || (max_ && x > *max_))
      fail(v, stage, name_, "value " + format_number(x) + " is out of range, expected " + bounds_text());
  };
  auto check_choice = [&](const ConfigValue& v, const std::string& s) {
    if (choices_.empty()) return;
    for (const auto& a : choices_)
      if (a == s) return;
    const std::string near = nearest(s, choices_);
    fail(v, stage, name_,
         "unknown value " + quote_text(s) + ", expected one of: " + join(choices_, ", ") +
             (near.empty() ? "" : " (did you mean " + quote_text(near) + "?)"));
  };
  auto check_path = [&](const ConfigValue& v, const std::filesystem::path& p) {
    if (!must_exist_) return;
    if (p.empty()) fail(v, stage, name_, "a path is required");
    if (const std::string why = missing_reason(p); !why.empty())
      fail(v, stage, name_, "path " + quote_text(p.string()) + " " + why);
  };
  auto check_length = [&](const ConfigValue& v, size_t n) {
    if (length_ && n != *length_)
      fail(v, stage, name_, "expected a list of " + std::to_string(*length_) + " values, got " + std::to_string(n));
  };
  auto int_el = [&](const ConfigValue& v) {
    int x = c.to_int(v);
    check_number(v, x);
    return x;
  };
  auto double_el = [&](const ConfigValue& v) {
    double x = c.to_double(v);
    check_number(v, x);
    return x;
  };
  auto string_el = [&](const ConfigValue& v) {
    std::string s = c.to_string(v);
    check_choice(v, s);
    return s;
  };
  auto path_el = [&](const ConfigValue& v) {
    auto p = c.to_path(v);
    check_path(v, p);
    return p;
  };

  std::visit(Overloaded{
                 [&](bool* b) { *b = c.to_bool(value); },
                 [&](int* i) { *i = int_el(value); },
                 [&](double* d) { *d = double_el(value); },
                 [&](std::string* s) { *s = string_el(value); },
                 [&](std::filesystem::path* p) { *p = path_el(value); },
                 [&](std::vector<int>* v) {
                   *v = c.to_list<int>(value, int_el);
                   check_length(value, v->size());
                 },
                 [&](std::vector<double>* v) {
                   *v = c.to_list<double>(value, double_el);
                   check_length(value, v->size());
                 },
                 [&](std::vector<std::string>* v) {
                   *v = c.to_list<std::string>(value, string_el);
                   check_length(value, v->size());
                 },
                 [&](std::vector<std::filesystem::path>* v) {
                   *v = c.to_list<std::filesystem::path>(value, path_el);
                   check_length(value, v->size());
                 },
             },
             target_);
  set_ = true;
}

Option& Params::push(Option option) {
  for (const auto& o : options_)
    if (o.name() == option.name()) throw std::logic_error("option '" + option.name() + "' is declared twice");
  options_.push_back(std::move(option));
  options_.back().record_default();
  return options_.back();
}

#define NT_PARAMS_ADD(T, DEF_T)                                                                 \
  Option& Params::add(const std::string& name, T* target, DEF_T def, const std::string& help) { \
    *target = def;                                                                              \
    return push(Option(name, target, help));                                                    \
  }
NT_PARAMS_ADD(bool, bool)
NT_PARAMS_ADD(int, int)
NT_PARAMS_ADD(double, double)
NT_PARAMS_ADD(std::string, const std::string&)
NT_PARAMS_ADD(std::filesystem::path, const std::filesystem::path&)
NT_PARAMS_ADD(std::vector<int>, std::vector<int>)
NT_PARAMS_ADD(std::vector<double>, std::vector<double>)
NT_PARAMS_ADD(std::vector<std::string>, std::vector<std::string>)
NT_PARAMS_ADD(std::vector<std::filesystem::path>, std::vector<std::filesystem::path>)
#undef NT_PARAMS_ADD

Option& Params::add_choice(const std::string& name, std::string* target, const std::string& def,
                           std::vector<std::string> allowed, const std::string& help) {
  *target = def;
  Option o(name, target, help);
  o.choices(std::move(allowed));
  return push(std::move(o));
}

Option* Params::find(const std::string& name) {
  for (auto& o : options_)
    if (o.name() == name) return &o;
  return nullptr;
}

std::vector<std::string> Params::names() const {
  std::vector<std::string> out;
  for (const auto& o : options_) out.push_back(o.name());
  return out;
}

void Params::assign(const std::string& option, const ConfigValue& value, const std::string& stage,
                    const SourceLocation& key_where) {
  Option* o = find(option);
  if (!o) {
    std::string message = "unknown option \"" + option + "\"";
    const std::string near = nearest(option, names());
    if (!near.empty())
      message += "; did you mean \"" + near + "\"?";
    else if (options_.empty())
      message += "; this stage has no options";
    else
      message += "; known options: " + join(names(), ", ");
    throw ConfigError(key_where, stage, "", message);
  }
  o->assign(value, stage);
}

void Params::assign(const ConfigValue& with, const std::string& stage) {
  if (with.kind == ConfigValue::Kind::Null) return;
  if (with.kind != ConfigValue::Kind::Map)
    throw ConfigError(with.where, stage, "",
                      std::string("expected a map of option: value under 'with', got a ") + with.kind_name());
  for (const auto& f : with.fields) assign(f.key, f.value, stage, f.key_where);
}

}  // namespace nt
