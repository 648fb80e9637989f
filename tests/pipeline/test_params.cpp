// SPDX-License-Identifier: BSD-3-Clause
// Option conversion and bounds, one value type at a time.
#include "pipeline/config.hpp"
#include "pipeline/errors.hpp"
#include "pipeline/params.hpp"
#include "pipeline/suggest.hpp"

#include <gtest/gtest.h>

namespace nt {
namespace {

ConfigValue yaml(const std::string& text) { return parse_yaml(text, "t.yaml", "/base"); }

std::string error_of(Params& p, const std::string& with) {
  try {
    p.assign(yaml(with), "s");
  } catch (const ConfigError& e) {
    return e.message();
  }
  return "no error";
}

TEST(Params, DefaultsAreSetAtDeclaration) {
  Params p;
  double sigma = -1;
  std::vector<int> sizes;
  p.add("sigma", &sigma, 0.25, "cm").min(0);
  p.add("sizes", &sizes, {1, 2}, "sizes");
  EXPECT_EQ(sigma, 0.25);
  EXPECT_EQ(sizes, (std::vector<int>{1, 2}));
  EXPECT_EQ(p.options()[0].default_text(), "0.25");
  EXPECT_EQ(p.options()[1].default_text(), "[1, 2]");
  EXPECT_EQ(p.options()[1].type_name(), "list of int");
  EXPECT_EQ(p.options()[0].bounds_text(), ">= 0");
}

TEST(Params, ConvertsEveryType) {
  Params p;
  bool b = false;
  int i = 0;
  double d = 0;
  std::string s, c;
  std::filesystem::path rel, abs;
  std::vector<double> ds;
  std::vector<std::string> ss;
  std::vector<std::filesystem::path> ps;
  p.add("b", &b, false, "");
  p.add("i", &i, 0, "");
  p.add("d", &d, 0.0, "");
  p.add("s", &s, "", "");
  p.add_choice("c", &c, "x", {"x", "y"}, "");
  p.add("rel", &rel, {}, "");
  p.add("abs", &abs, {}, "");
  p.add("ds", &ds, {}, "");
  p.add("ss", &ss, {}, "");
  p.add("ps", &ps, {}, "");
  p.assign(yaml("{b: yes, i: -42, d: 1.5e-3, s: hello world, c: y, rel: models/m, abs: /opt/x, ds: [1, 2.5],"
                " ss: one, ps: [a, /b]}"),
           "s");
  EXPECT_TRUE(b);
  EXPECT_EQ(i, -42);
  EXPECT_DOUBLE_EQ(d, 1.5e-3);
  EXPECT_EQ(s, "hello world");
  EXPECT_EQ(c, "y");
  EXPECT_EQ(rel, "/base/models/m");  // relative to the config file's folder
  EXPECT_EQ(abs, "/opt/x");
  EXPECT_EQ(ds, (std::vector<double>{1, 2.5}));
  EXPECT_EQ(ss, (std::vector<std::string>{"one"}));  // a lone value is a list of one
  EXPECT_EQ(ps, (std::vector<std::filesystem::path>{"/base/a", "/b"}));
  EXPECT_TRUE(p.find("d")->was_set());
}

TEST(Params, RejectsWhatDoesNotConvert) {
  Params p;
  int i = 0;
  double d = 0;
  std::vector<double> ds;
  std::vector<std::string> cs;
  p.add("i", &i, 0, "").range(-5, 5);
  p.add("d", &d, 0.0, "").range(0, 1);
  p.add("ds", &ds, {}, "").min(0);
  p.add("cs", &cs, {}, "").choices({"json", "svg"});
  EXPECT_EQ(error_of(p, "{i: 3x}"), "expected a whole number, got \"3x\"");
  EXPECT_EQ(error_of(p, "{i: 99999999999}"), "whole number 99999999999 is out of range");
  EXPECT_EQ(error_of(p, "{i: 6}"), "value 6 is out of range, expected [-5, 5]");
  EXPECT_EQ(error_of(p, "{i: -5}"), "no error");
  EXPECT_EQ(error_of(p, "{d: .nan}"), "expected a number, got \".nan\"");
  EXPECT_EQ(error_of(p, "{d: inf}"), "expected a finite number, got \"inf\"");
  EXPECT_EQ(error_of(p, "{d: 1.0000001}"), "value 1.0000001 is out of range, expected [0, 1]");
  EXPECT_EQ(error_of(p, "{d: {a: 1}}"), "expected a number, got a map");
  EXPECT_EQ(error_of(p, "{ds: [1, -2]}"), "value -2 is out of range, expected >= 0");
  EXPECT_EQ(error_of(p, "{ds: {a: 1}}"), "expected a list, got a map");
  EXPECT_EQ(error_of(p, "{cs: [json, png]}"),
            "unknown value \"png\", expected one of: json, svg (did you mean \"svg\"?)");
  EXPECT_EQ(error_of(p, "{i: 2, d: 0.5}"), "no error");
  EXPECT_EQ(i, 2);
  EXPECT_EQ(d, 0.5);
}

TEST(Params, DeclaringTwiceIsAProgrammingError) {
  Params p;
  int a = 0;
  p.add("a", &a, 1, "");
  EXPECT_THROW(p.add("a", &a, 1, ""), std::logic_error);
}

TEST(Suggest, NearestCatchesTyposOnly) {
  EXPECT_EQ(edit_distance("sigma", "sigam"), 1);
  EXPECT_EQ(nearest("sigam", {"seed", "sigma"}), "sigma");
  EXPECT_EQ(nearest("pionts", {"points", "method"}), "points");
  EXPECT_EQ(nearest("colour", {"points", "method"}), "");
}

}  // namespace
}  // namespace nt
