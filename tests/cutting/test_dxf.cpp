// SPDX-License-Identifier: BSD-3-Clause
// DXF-AAMA: read back with dxflib and with an independent reader (ezdxf),
// the same pieces, outlines within the chord tolerance, the notches counted.
#include "cutting/dxf.hpp"

#include "garment/errors.hpp"
#include "garment/geometry.hpp"
#include "garment/specification.hpp"
#include "../garment/test_support.hpp"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <set>

namespace nt {
namespace {

namespace fs = std::filesystem;

struct Block {
  std::map<std::string, std::vector<std::vector<Eigen::Vector2d>>> polylines;  // by layer
  std::map<std::string, std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>> lines;
  std::map<std::string, int> points;
  std::vector<std::string> texts;
  bool closed = true;
};

// Everything dxflib reads, by block (the entities section as "").
struct Reader : DL_CreationAdapter {
  std::map<std::string, Block> blocks;
  std::vector<std::string> inserts;
  std::string current;
  std::vector<Eigen::Vector2d>* polyline = nullptr;

  Block& here() { return blocks[current]; }
  void addBlock(const DL_BlockData& d) override { current = d.name; }
  void endBlock() override { current.clear(); }
  void addPolyline(const DL_PolylineData& d) override {
    auto& list = here().polylines[attributes.getLayer()];
    list.emplace_back();
    polyline = &list.back();
    if (!(d.flags & 1)) here().closed = false;
  }
  void addVertex(const DL_VertexData& d) override {
    if (polyline) polyline->emplace_back(d.x, d.y);
  }
  void endSequence() override { polyline = nullptr; }
  void addPoint(const DL_PointData&) override { ++here().points[attributes.getLayer()]; }
  void addLine(const DL_LineData& d) override {
    here().lines[attributes.getLayer()].push_back({{d.x1, d.y1}, {d.x2, d.y2}});
  }
  void addText(const DL_TextData& d) override { here().texts.push_back(d.text); }
  void addInsert(const DL_InsertData& d) override { inserts.push_back(d.name); }
};

std::vector<OutlinePoint> in_cm(const std::vector<Eigen::Vector2d>& mm) {
  std::vector<OutlinePoint> out;
  for (const auto& p : mm) out.push_back({p / 10, false});
  return out;
}

int turn_points(const CuttingPiece& piece) {
  int n = 0;
  for (const auto* line : {&piece.cut_line, &piece.sew_line})
    for (const auto& p : *line) n += p.turn;
  return n;
}

size_t expected_notches(const Pattern& pattern, const Panel& panel, const CuttingOptions& options) {
  std::set<int> stitched;
  for (const Stitch& s : pattern.stitches) {
    if (s.a.panel == panel.name) stitched.insert(s.a.edge);
    if (s.b.panel == panel.name) stitched.insert(s.b.edge);
  }
  size_t n = 0;
  for (int e : stitched) n += edge_length(panel, e) > options.long_edge_cm ? 3 : 2;
  return n;
}

const fs::path kExamples = fs::path(NT_TEST_DATA_DIR) / ".." / ".." / "examples";

TEST(Dxf, DxflibReadsBackEveryPieceWithItsOutlinesNotchesGrainAndText) {
  test::ScratchDir dir;
  const Pattern pattern = read_specification(kExamples / "skirt_waistband" / "specification.json");
  CuttingOptions options;
  options.seam_allowance_cm = 1.5;
  options.hem_allowance_cm = 3;
  const fs::path file = dir.path() / "pattern.dxf";
  write_dxf_aama(pattern, options, file);

  Reader reader;
  DL_Dxf dxf;
  ASSERT_TRUE(dxf.in(file.string(), &reader));
  const auto pieces = cutting_pieces(pattern, options);
  ASSERT_EQ(reader.inserts.size(), pattern.panels.size());
  for (size_t k = 0; k < pattern.panels.size(); ++k) {
    const Panel& panel = pattern.panels[k];
    SCOPED_TRACE(panel.name);
    EXPECT_EQ(reader.inserts[k], dxf_block_name(panel.name));
    ASSERT_TRUE(reader.blocks.count(dxf_block_name(panel.name)));
    const Block& block = reader.blocks.at(dxf_block_name(panel.name));
    EXPECT_TRUE(block.closed);
    ASSERT_EQ(block.polylines.at("1").size(), 1u);
    ASSERT_EQ(block.polylines.at("14").size(), 1u);
    const auto boundary = in_cm(block.polylines.at("1")[0]);
    const auto sew = in_cm(block.polylines.at("14")[0]);
    // The sew line follows the panel's own curves within the tolerance (0.1 mm).
    std::vector<OutlinePoint> truth;
    for (int e = 0; e < int(panel.edges.size()); ++e)
      for (const auto& p : sample_edge(panel, e, 100)) truth.push_back({p, false});
    EXPECT_LE(farthest_distance(truth, sew), options.chord_tolerance_cm + 1e-6);
    EXPECT_LE(farthest_distance(sew, truth), options.chord_tolerance_cm + 0.01);
    // The boundary is the cut line: at least the smaller allowance from the sew line everywhere.
    ASSERT_EQ(boundary.size(), pieces[k].cut_line.size());
    for (size_t i = 0; i < boundary.size(); ++i) EXPECT_LT((boundary[i].at - pieces[k].cut_line[i].at).norm(), 1e-6);
    EXPECT_GE(nearest_distance(boundary, sew), 1.5 - 1e-6);
    // Turn points: the panel's corners, on the boundary and on the sew line.
    EXPECT_EQ(block.points.at("2"), turn_points(pieces[k]));
    EXPECT_EQ(block.lines.count("4") ? block.lines.at("4").size() : 0u, expected_notches(pattern, panel, options));
    ASSERT_EQ(block.lines.at("7").size(), 1u);
    const auto& grain = block.lines.at("7")[0];
    EXPECT_NEAR(grain.first.x(), grain.second.x(), 1e-9);  // along the panel's y axis
    EXPECT_GT(grain.second.y(), grain.first.y());
    EXPECT_NE(std::find(block.texts.begin(), block.texts.end(), "Piece Name: " + panel.name), block.texts.end());
    EXPECT_NE(std::find(block.texts.begin(), block.texts.end(), "Quantity: 1"), block.texts.end());
  }
  const auto& style = reader.blocks[""].texts;
  EXPECT_NE(std::find(style.begin(), style.end(), "Units: METRIC"), style.end());
}

TEST(Dxf, AnIndependentReaderSeesTheSamePieces) {
  test::ScratchDir dir;
  for (const char* example : {"tee", "jacket", "pants_straight_sides"}) {
    SCOPED_TRACE(example);
    const Pattern pattern = read_specification(kExamples / example / "specification.json");
    const CuttingOptions options;
    const fs::path file = dir.path() / (std::string(example) + ".dxf");
    write_dxf_aama(pattern, options, file);
    const std::string command = std::string(NT_PYTHON) + " " + NT_READ_DXF + " " + file.string();
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string text;
    char chunk[4096];
    for (size_t n; (n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0;) text.append(chunk, n);
    ASSERT_EQ(::pclose(pipe), 0) << command << "\n" << text;
    const nlohmann::json read = nlohmann::json::parse(text);
    EXPECT_EQ(read["version"], "AC1009");
    EXPECT_EQ(read["insunits"], 4);  // millimetres
    EXPECT_EQ(read["audit_errors"], 0);
    ASSERT_EQ(read["blocks"].size(), pattern.panels.size());
    ASSERT_EQ(read["inserts"].size(), pattern.panels.size());
    const auto pieces = cutting_pieces(pattern, options);
    for (size_t k = 0; k < pattern.panels.size(); ++k) {
      const Panel& panel = pattern.panels[k];
      SCOPED_TRACE(panel.name);
      const auto& block = read["blocks"][dxf_block_name(panel.name)];
      ASSERT_TRUE(block.is_object());
      EXPECT_TRUE(block["boundary_closed"].get<bool>());
      std::vector<Eigen::Vector2d> boundary_mm, sew_mm;
      for (const auto& p : block["boundary"]) boundary_mm.emplace_back(p[0].get<double>(), p[1].get<double>());
      for (const auto& p : block["sew"]) sew_mm.emplace_back(p[0].get<double>(), p[1].get<double>());
      const auto boundary = in_cm(boundary_mm), sew = in_cm(sew_mm);
      std::vector<OutlinePoint> truth;
      for (int e = 0; e < int(panel.edges.size()); ++e)
        for (const auto& p : sample_edge(panel, e, 100)) truth.push_back({p, false});
      EXPECT_LE(farthest_distance(truth, sew), options.chord_tolerance_cm + 1e-6);
      ASSERT_EQ(boundary.size(), pieces[k].cut_line.size());
      for (size_t i = 0; i < boundary.size(); ++i)
        EXPECT_LT((boundary[i].at - pieces[k].cut_line[i].at).norm(), 1e-6);
      EXPECT_EQ(block["notches"].size(), expected_notches(pattern, panel, options));
      EXPECT_EQ(block["turn_points"].get<int>(), turn_points(pieces[k]));
      bool named = false;
      for (const auto& t : block["texts"]) named = named || t == "Piece Name: " + panel.name;
      EXPECT_TRUE(named);
    }
  }
}

TEST(Dxf, PanelNamesThatMeetAsBlockNamesStayApart) {
  test::ScratchDir dir;
  Pattern pattern;
  pattern.panels = {test::rectangle("left front", 10, 20), test::rectangle("left_front", 10, 20)};
  const fs::path file = dir.path() / "names.dxf";
  write_dxf_aama(pattern, {}, file);
  Reader reader;
  DL_Dxf dxf;
  ASSERT_TRUE(dxf.in(file.string(), &reader));
  EXPECT_EQ(reader.inserts, (std::vector<std::string>{"left_front", "left_front_2"}));
  EXPECT_EQ(reader.blocks["left_front_2"].texts.front(), "Piece Name: left_front");
}

TEST(Dxf, AFileThatCannotBeWrittenIsAFileErrorAndLeavesNothing) {
  test::ScratchDir dir;
  const Pattern pattern = read_specification(kExamples / "tee" / "specification.json");
  const fs::path file = dir.path() / "missing" / "pattern.dxf";
  const std::string message = test::message_of<FileError>([&] { write_dxf_aama(pattern, {}, file); });
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
}  // namespace nt
