// SPDX-License-Identifier: BSD-3-Clause
#include "garment/edge_loops.hpp"
#include "garment/specification.hpp"

#include "garment/errors.hpp"
#include "test_support.hpp"

#include <nlohmann/json.hpp>

namespace nt {
namespace {

using test::message_of;
using test::spec_file;

TEST(Specification, ReadsTheSkirt) {
  const Pattern pattern = read_specification(spec_file("skirt_2_panels.json"));
  EXPECT_EQ(pattern.name, "skirt_2_panels");
  // The file lists "back" first; panel_order puts "front" first.
  ASSERT_EQ(pattern.panels.size(), 2u);
  EXPECT_EQ(pattern.panels[0].name, "front");
  EXPECT_EQ(pattern.panels[1].name, "back");
  EXPECT_EQ(pattern.panel_order, (std::vector<std::string>{"front", "back"}));

  const Panel& back = pattern.panels[1];
  EXPECT_EQ(back.vertices[2], Eigen::Vector2d(20.123456789012345, 35.0));
  EXPECT_EQ(back.translation, Eigen::Vector3d(0, -10, -15.5));
  EXPECT_EQ(back.rotation_deg, Eigen::Vector3d(0, 180, 0));
  EXPECT_EQ(back.panel_class, "skirt_back");
  const Panel& front = pattern.panels[0];
  ASSERT_EQ(front.edges.size(), 4u);
  EXPECT_EQ(front.edges[2], (Edge{2, 3, true, {0.3333333333333333, 0.1}}));
  EXPECT_FALSE(front.edges[1].curved);
  EXPECT_EQ(nlohmann::json::parse(front.extra_json),
            nlohmann::json::parse(R"({"design_note": {"made_by": "hand", "version": 2}})"));
  EXPECT_TRUE(back.extra_json.empty());

  ASSERT_EQ(pattern.stitches.size(), 2u);
  EXPECT_EQ(pattern.stitches[0].a, (EdgeRef{"front", 1}));
  EXPECT_EQ(pattern.stitches[0].b, (EdgeRef{"back", 3}));

  const auto extra = nlohmann::json::parse(pattern.extra_json);
  EXPECT_TRUE(extra.contains("parameters"));
  EXPECT_EQ(extra.at("parameter_order"), nlohmann::json::parse(R"(["length"])"));
  EXPECT_EQ(nlohmann::json::parse(pattern.extra_properties),
            nlohmann::json::parse(R"({"normalize_panel_translation": false})"));
  EXPECT_EQ(nlohmann::json::parse(pattern.extra_pattern), nlohmann::json::parse(R"({"template": "skirt_2_panels"})"));
}

TEST(Specification, RoundTripIsExact) {
  const Pattern original = read_specification(spec_file("skirt_2_panels.json"));
  const std::string text = format_specification(original);
  Pattern again = parse_specification(text, "formatted");
  again.name = original.name;
  EXPECT_EQ(again, original);
  EXPECT_EQ(format_specification(again), text);  // deterministic

  test::ScratchDir dir;
  const auto file = dir.path() / "skirt_2_panels" / "specification.json";
  std::filesystem::create_directories(file.parent_path());
  write_specification(original, file);
  EXPECT_EQ(read_specification(file), original);  // name from the sample folder

  const auto written = nlohmann::json::parse(test::read_text(file));
  EXPECT_EQ(written.at("properties").at("units_in_meter"), 100);
  EXPECT_EQ(written.at("properties").at("curvature_coords"), "relative");
  EXPECT_EQ(written.at("properties").at("normalized_edge_loops"), true);
  EXPECT_EQ(written.at("properties").at("normalize_panel_translation"), false);
  EXPECT_EQ(written.at("pattern").at("panels").at("front").at("panel_class"), "skirt_front");
  EXPECT_EQ(written.at("pattern").at("panels").at("front").at("design_note").at("version"), 2);
  EXPECT_EQ(written.at("pattern").at("template"), "skirt_2_panels");
  EXPECT_TRUE(written.contains("parameters"));
  EXPECT_FALSE(written.at("pattern").at("panels").at("front").at("edges").at(1).contains("curvature"));
}

TEST(Specification, PanelsAreWrittenInPanelOrder) {
  const Pattern pattern = read_specification(spec_file("skirt_2_panels.json"));
  const std::string text = format_specification(pattern);
  EXPECT_LT(text.find("\"front\": {"), text.find("\"back\": {"));
  Pattern reordered = pattern;
  reordered.panel_order = {"back", "front"};
  const std::string text2 = format_specification(reordered);
  EXPECT_LT(text2.find("\"back\": {"), text2.find("\"front\": {"));
}

TEST(Specification, NormalizedLoopsRoundTripAndAreDeclared) {
  const Pattern pattern = read_specification(spec_file("clockwise.json"));
  const std::string text = format_specification(pattern);
  EXPECT_EQ(nlohmann::json::parse(text).at("properties").at("normalized_edge_loops"), true);
  Pattern again = parse_specification(text, "formatted");
  again.name = pattern.name;
  EXPECT_EQ(again, pattern);
}

TEST(Specification, UnnormalizedLoopsAreDeclaredSoAndFixedOnRead) {
  Pattern pattern;
  pattern.panels = {test::rectangle("r", 4, 2)};
  std::rotate(pattern.panels[0].edges.begin(), pattern.panels[0].edges.begin() + 1, pattern.panels[0].edges.end());
  const std::string text = format_specification(pattern);
  EXPECT_EQ(nlohmann::json::parse(text).at("properties").at("normalized_edge_loops"), false);
  EXPECT_EQ(parse_specification(text, "t").panels[0], test::rectangle("r", 4, 2));
}

TEST(Specification, ALoopSaidToBeNormalizedIsCheckedAndFixed) {
  // Found by fuzz/fuzz_specification: "normalized_edge_loops": true over a
  // loop that a far-bulging curve turns clockwise; it was read as it stood,
  // written as not normalized, and read back as another pattern.
  const std::string text =
      R"({"pattern": {"panels": {"p": {"translation": [0, 0, 0], "rotation": [0, 0, 0],
          "vertices": [[0, 0], [50, 0], [50, 25], [0, 25]],
          "edges": [{"endpoints": [0, 1], "curvature": [0.5, 4.1]}, {"endpoints": [1, 2]},
                    {"endpoints": [2, 3]}, {"endpoints": [3, 0]}]}}, "stitches": []},
          "properties": {"curvature_coords": "relative", "units_in_meter": 100, "normalized_edge_loops": true}})";
  const Pattern read = parse_specification(text, "claims.json");
  EXPECT_TRUE(edge_loop_is_normalized(read.panels[0]));
  const std::string written = format_specification(read);
  EXPECT_EQ(nlohmann::json::parse(written).at("properties").at("normalized_edge_loops"), true);
  Pattern again = parse_specification(written, "again.json");
  again.name = read.name;
  EXPECT_EQ(again, read);
}

TEST(Specification, MetresAreConvertedToCentimetres) {
  const Pattern pattern = read_specification(spec_file("units_in_meter_1.json"));
  const Panel& p = pattern.panels.at(0);
  EXPECT_EQ(p.vertices[1], Eigen::Vector2d(50, 0));
  EXPECT_EQ(p.vertices[2], Eigen::Vector2d(50, 25));
  EXPECT_DOUBLE_EQ(p.translation.x(), 10);
  EXPECT_DOUBLE_EQ(p.translation.y(), -20);
  EXPECT_DOUBLE_EQ(p.translation.z(), 35);
  EXPECT_EQ(p.rotation_deg, Eigen::Vector3d(0, 90, 0));        // angles are not lengths
  EXPECT_EQ(p.edges[0].curvature, Eigen::Vector2d(0.5, 0.1));  // relative: unitless
  const auto written = nlohmann::json::parse(format_specification(pattern));
  EXPECT_EQ(written.at("properties").at("units_in_meter"), 100);
  EXPECT_EQ(written.at("pattern").at("panels").at("panel").at("vertices").at(2), nlohmann::json::parse("[50.0, 25.0]"));
}

TEST(Specification, AbsoluteControlPointsBecomeRelative) {
  // Millimetres, control points (50, -20) mm and (30, 110) mm.
  const Pattern pattern = read_specification(spec_file("absolute_mm.json"));
  const Panel& p = pattern.panels.at(0);
  EXPECT_EQ(p.vertices[2], Eigen::Vector2d(10, 10));
  EXPECT_EQ(p.translation, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(p.edges[0].curvature.x(), 0.5, 1e-15);
  EXPECT_NEAR(p.edges[0].curvature.y(), -0.2, 1e-15);
  EXPECT_NEAR(p.edges[2].curvature.x(), 0.7, 1e-15);
  EXPECT_NEAR(p.edges[2].curvature.y(), -0.1, 1e-15);
}

TEST(Specification, SyntaxErrorNamesFileAndLine) {
  const std::string message = message_of<PatternError>([] { read_specification(spec_file("syntax_error.json")); });
  EXPECT_NE(message.find("syntax_error.json:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("JSON syntax error"), std::string::npos) << message;
}

TEST(Specification, ANumberTooLargeForADoubleIsAPatternError) {
  // Found by fuzz/fuzz_specification: nlohmann's out_of_range escaped as a
  // bare std::exception ("[json.exception.out_of_range.406] ...").
  const std::string message = message_of<PatternError>(
      [] { parse_specification(R"({"pattern": {"panels": {}, "stitches": []}, "x": 35.6e148375})", "big.json"); });
  EXPECT_EQ(message, "big.json: number overflow parsing '35.6e148375' (a number out of range)");
}

TEST(Specification, BadVertexIndexNamesTheLocation) {
  const auto file = spec_file("bad_vertex_index.json");
  const std::string message = message_of<PatternError>([&] { read_specification(file); });
  EXPECT_EQ(message, file.string() +
                         ": pattern.panels.front.edges[3].endpoints: vertex 7 does not exist (panel has 5 vertices)");
}

TEST(Specification, WrongTypeNamesTheLocation) {
  const std::string message = message_of<PatternError>([] { read_specification(spec_file("wrong_type.json")); });
  EXPECT_NE(message.find("wrong_type.json: pattern.panels.front.vertices: expected an array, got string"),
            std::string::npos)
      << message;
}

TEST(Specification, MisspelledEdgeKeyIsAnError) {
  const std::string message = message_of<PatternError>([] { read_specification(spec_file("unknown_edge_key.json")); });
  EXPECT_NE(message.find("pattern.panels.a.edges[1]: unknown key 'curvture' (expected endpoints, curvature)"),
            std::string::npos)
      << message;
}

TEST(Specification, StructureErrors) {
  EXPECT_NE(message_of<PatternError>([] {
              parse_specification(R"({"properties": {}})", "s.json");
            }).find("s.json: missing key 'pattern'"),
            std::string::npos);
  const std::string three =
      R"({"pattern": {"panels": {}, "stitches": [[{"panel": "a", "edge": 0}, {"panel": "b", "edge": 0}, {"panel": "c", "edge": 0}]]}})";
  EXPECT_NE(message_of<PatternError>([&] {
              parse_specification(three, "s.json");
            }).find("s.json: pattern.stitches[0]: a stitch joins 2 edges, got 3 entries"),
            std::string::npos);
  const std::string units = R"({"pattern": {"panels": {}}, "properties": {"units_in_meter": -1}})";
  EXPECT_NE(message_of<PatternError>([&] {
              parse_specification(units, "s.json");
            }).find("s.json: properties.units_in_meter: must be positive"),
            std::string::npos);
  const std::string coords = R"({"pattern": {"panels": {}}, "properties": {"curvature_coords": "polar"}})";
  EXPECT_NE(message_of<PatternError>([&] {
              parse_specification(coords, "s.json");
            }).find("properties.curvature_coords: unknown value 'polar'"),
            std::string::npos);
  const std::string index =
      R"({"pattern": {"panels": {"a": {"vertices": [], "edges": [{"endpoints": [0.5, 1]}], "translation": [0,0,0], "rotation": [0,0,0]}}}})";
  EXPECT_NE(message_of<PatternError>([&] {
              parse_specification(index, "s.json");
            }).find("s.json: pattern.panels.a.edges[0].endpoints[0]: expected an integer, got number"),
            std::string::npos);
}

TEST(Specification, InvalidFileListsAllProblems) {
  const std::string message =
      message_of<PatternError>([] { read_specification(spec_file("open_loop_and_bad_stitches.json")); });
  EXPECT_NE(message.find("3 problems:"), std::string::npos) << message;
  EXPECT_NE(message.find("pattern.panels.a.edges[2]: starts at vertex 3, but edges[1] ends at vertex 2"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("pattern.stitches[1]: edge 0 of panel 'b' is already in pattern.stitches[0]"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("pattern.stitches[2][1].panel: no panel named 'ghost'"), std::string::npos) << message;
}

TEST(Specification, MissingFileIsAFileError) {
  const std::string message = message_of<FileError>([] { read_specification(spec_file("no_such.json")); });
  EXPECT_NE(message.find("no_such.json"), std::string::npos);
  EXPECT_NE(message.find("No such file"), std::string::npos);
}

TEST(Specification, ExtrasMayNotShadowModelKeys) {
  Pattern pattern;
  pattern.panels = {test::rectangle("r", 4, 2)};
  pattern.extra_json = R"({"pattern": 1})";
  EXPECT_NE(message_of<PatternError>([&] { format_specification(pattern); }).find("key 'pattern' is not extra"),
            std::string::npos);
  pattern.extra_json = "[1]";
  EXPECT_NE(message_of<PatternError>([&] { format_specification(pattern); }).find("must hold a JSON object"),
            std::string::npos);
}

TEST(Specification, WritingAnInvalidPatternFails) {
  Pattern pattern;
  pattern.panels = {test::rectangle("r", 4, 2)};
  pattern.panels[0].edges.pop_back();
  test::ScratchDir dir;
  EXPECT_THROW(write_specification(pattern, dir.path() / "specification.json"), PatternError);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "specification.json"));
}

}  // namespace
}  // namespace nt
