// SPDX-License-Identifier: BSD-3-Clause
#include "garment/panel_classes.hpp"

#include "garment/errors.hpp"
#include "test_support.hpp"

namespace nt {
namespace {

using test::message_of;

TEST(PanelClasses, DefaultsAreThe23ClassesInOrder) {
  const PanelClasses classes = PanelClasses::defaults();
  ASSERT_EQ(classes.size(), 23);
  EXPECT_EQ(classes.name(0), "top_front");
  EXPECT_EQ(classes.name(1), "top_front_left");
  EXPECT_EQ(classes.name(7), "hood_left");
  EXPECT_EQ(classes.name(17), "wb_front");
  EXPECT_EQ(classes.name(22), "pant_back_right");
  EXPECT_EQ(classes.index_of("skirt_back_left"), 15);
  EXPECT_EQ(classes.index_of("sleeve_rb"), 6);
  EXPECT_FALSE(classes.index_of("Top_Front").has_value());
  EXPECT_FALSE(classes.index_of("").has_value());
}

TEST(PanelClasses, ShippedFileEqualsDefaults) {
  const PanelClasses shipped = PanelClasses::load(std::filesystem::path(NT_CONFIG_DIR) / "panel_classes.json");
  EXPECT_EQ(shipped, PanelClasses::defaults());
  EXPECT_EQ(shipped.names(), PanelClasses::defaults().names());
}

TEST(PanelClasses, AliasesMapToTheirClass) {
  const PanelClasses classes = PanelClasses::parse(
      R"({"classes": [{"name": "top_front", "aliases": ["front", "Front"]}, "top_back", {"name": "sleeve_lf"}]})",
      "c.json");
  ASSERT_EQ(classes.size(), 3);
  EXPECT_EQ(classes.index_of("front"), 0);
  EXPECT_EQ(classes.index_of("Front"), 0);
  EXPECT_EQ(classes.index_of("top_back"), 1);
  EXPECT_EQ(classes.index_of("sleeve_lf"), 2);
  EXPECT_FALSE(classes.index_of("back").has_value());
  EXPECT_EQ(PanelClasses::parse(classes.format(), "formatted"), classes);
}

TEST(PanelClasses, ErrorsNameTheLocation) {
  EXPECT_EQ(message_of<PanelClassesError>(
                [] { PanelClasses::parse(R"({"classes": ["a", "b", {"name": "c"}, {"name": "b"}]})", "c.json"); }),
            "c.json: classes[3].name: duplicate: 'b' is already the name of classes[1]");
  EXPECT_EQ(message_of<PanelClassesError>([] {
              PanelClasses::parse(
                  R"({"classes": [{"name": "a", "aliases": ["x"]}, {"name": "b", "aliases": ["y", "x"]}]})", "c.json");
            }),
            "c.json: classes[1].aliases[1]: duplicate: 'x' is already an alias of 'a' (classes[0])");
  EXPECT_EQ(message_of<PanelClassesError>([] { PanelClasses::parse(R"({"classes": [{"aliases": []}]})", "c.json"); }),
            "c.json: classes[0]: missing key 'name'");
  EXPECT_EQ(message_of<PanelClassesError>([] { PanelClasses::parse(R"({"panels": []})", "c.json"); }),
            "c.json: unknown key 'panels' (expected classes)");
  EXPECT_EQ(message_of<PanelClassesError>([] { PanelClasses::parse(R"(["top_front"])", "c.json"); }),
            "c.json: expected an object, got array");
  EXPECT_EQ(message_of<PanelClassesError>([] { PanelClasses::parse(R"({"classes": [3]})", "c.json"); }),
            "c.json: classes[0]: expected a class name or {\"name\": ..., \"aliases\": [...]}");
  EXPECT_NE(message_of<PanelClassesError>([] {
              PanelClasses::parse("{\"classes\": [\n\"a\",,]}", "c.json");
            }).find("c.json:2:5: JSON syntax error"),
            std::string::npos);
  EXPECT_THROW(PanelClasses::load("/nonexistent/panel_classes.json"), FileError);
}

TEST(PanelClasses, ConstructorRejectsDuplicates) {
  using Classes = std::vector<PanelClasses::Class>;
  EXPECT_THROW(PanelClasses(Classes{{"a", {}}, {"a", {}}}), PanelClassesError);
  EXPECT_THROW(PanelClasses(Classes{{"", {}}}), PanelClassesError);
  EXPECT_THROW(PanelClasses(Classes{{"a", {"b"}}, {"b", {}}}), PanelClassesError);
  EXPECT_EQ(PanelClasses(Classes{{"a", {"b"}}, {"c", {}}}).index_of("b"), 0);
}

}  // namespace
}  // namespace nt
