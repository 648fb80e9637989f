// SPDX-License-Identifier: BSD-3-Clause
#include "cutting/dxf.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"

#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

namespace nt {
namespace {

constexpr double kMm = 10.0;       // the file's unit per centimetre
constexpr double kGapCm = 5.0;     // between inserted pieces
constexpr double kTextCm = 1.0;    // height of the piece text

// ASTM D6673 layers, by number.
const char* const kBoundary = "1";
const char* const kTurnPoints = "2";
const char* const kCurvePoints = "3";
const char* const kNotches = "4";
const char* const kGrainLine = "7";
const char* const kSewLine = "14";

// dxflib's writer flushes its file after every real number: about 3,000
// write calls for one pattern, most of the time of writing it. This one
// formats the numbers the same way (16 decimals, trailing zeros cut, at
// least one decimal) and leaves the flushing to the stream.
class BufferedWriter : public DL_WriterA {
 public:
  using DL_WriterA::DL_WriterA;
  void dxfReal(int gc, double value) const override {
    char text[64];
    std::snprintf(text, sizeof text, "%.16f", value);
    char* dot = std::strchr(text, '.');
    if (!dot) dot = std::strchr(text, ',');  // a locale's decimal comma
    if (dot) {
      *dot = '.';
      char* end = text + std::strlen(text);
      while (end > dot + 2 && end[-1] == '0') --end;
      *end = '\0';
    }
    dxfString(gc, text);
  }
};

DL_Attributes on(const char* layer) { return DL_Attributes(layer, 256, -1, "BYLAYER", 1.0); }  // colour BYLAYER

void polyline(DL_Dxf& dxf, DL_WriterA& dw, const std::vector<OutlinePoint>& line, const char* layer) {
  dxf.writePolyline(dw, DL_PolylineData(int(line.size()), 0, 0, 1 /* closed */), on(layer));
  for (const auto& p : line) dxf.writeVertex(dw, DL_VertexData(p.at.x() * kMm, p.at.y() * kMm, 0, 0));
  dxf.writePolylineEnd(dw);
}

void points(DL_Dxf& dxf, DL_WriterA& dw, const std::vector<OutlinePoint>& line) {
  for (const auto& p : line)
    dxf.writePoint(dw, DL_PointData(p.at.x() * kMm, p.at.y() * kMm, 0), on(p.turn ? kTurnPoints : kCurvePoints));
}

void line(DL_Dxf& dxf, DL_WriterA& dw, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const char* layer) {
  dxf.writeLine(dw, DL_LineData(a.x() * kMm, a.y() * kMm, 0, b.x() * kMm, b.y() * kMm, 0), on(layer));
}

void text(DL_Dxf& dxf, DL_WriterA& dw, const Eigen::Vector2d& at, const std::string& words, const char* layer) {
  dxf.writeText(dw,
                DL_TextData(at.x() * kMm, at.y() * kMm, 0, at.x() * kMm, at.y() * kMm, 0, kTextCm * kMm, 1.0, 0, 0,
                            0, words, "STANDARD", 0.0),
                on(layer));
}

// DXF text is one line of 8-bit characters: keep it printable ASCII.
std::string plain(const std::string& words) {
  std::string out;
  for (unsigned char c : words) out += (c >= 32 && c < 127) ? char(c) : '_';
  return out;
}

void write_tables(DL_Dxf& dxf, DL_WriterA& dw) {
  dxf.writeHeader(dw);
  dw.dxfString(9, "$INSUNITS");
  dw.dxfInt(70, 4);  // millimetres
  dw.sectionEnd();
  dw.sectionTables();
  dxf.writeVPort(dw);
  dw.tableLinetypes(1);
  dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw.tableEnd();
  const char* const layers[] = {"0", kBoundary, kTurnPoints, kCurvePoints, kNotches, kGrainLine, kSewLine};
  dw.tableLayers(int(std::size(layers)));
  for (const char* layer : layers)
    dxf.writeLayer(dw, DL_LayerData(layer, 0), DL_Attributes("", 7, 0, "CONTINUOUS", 1.0));
  dw.tableEnd();
  dw.tableStyle(1);
  dxf.writeStyle(dw, DL_StyleData("STANDARD", 0, 0.0, 1.0, 0.0, 0, kTextCm * kMm, "txt", ""));
  dw.tableEnd();
  dxf.writeView(dw);
  dxf.writeUcs(dw);
  dw.tableAppid(1);
  dxf.writeAppid(dw, "ACAD");
  dw.tableEnd();
  dxf.writeDimStyle(dw, 2.5, 1.25, 0.625, 0.625, 2.5);
  dw.sectionEnd();
}

bool ends_with_eof(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 16);
  std::string end(size_t(tail), '\0');
  in.seekg(size - tail);
  in.read(end.data(), tail);
  return in && end.find("EOF") != std::string::npos;
}

}  // namespace

std::string dxf_block_name(const std::string& panel_name) {
  std::string out;
  for (unsigned char c : panel_name) out += (std::isalnum(c) || c == '_' || c == '-' || c == '$') ? char(c) : '_';
  return out.empty() ? "_" : out;
}

void write_dxf_aama(const Pattern& pattern, const CuttingOptions& options, const std::filesystem::path& file) {
  const std::vector<CuttingPiece> pieces = cutting_pieces(pattern, options);
  // Block names, unique: "a b" and "a_b" would both be a_b.
  std::vector<std::string> names;
  for (const CuttingPiece& piece : pieces) {
    std::string name = dxf_block_name(piece.name);
    for (int k = 2; std::find(names.begin(), names.end(), name) != names.end(); ++k)
      name = dxf_block_name(piece.name) + "_" + std::to_string(k);
    names.push_back(name);
  }
  const std::filesystem::path temporary = temporary_path_for(file);
  {
    DL_Dxf dxf;
    // out() sets the version the entity writers follow; its own writer is
    // not used (it opens the null device).
    delete dxf.out("/dev/null", DL_VERSION_R12);
    auto dw = std::make_unique<BufferedWriter>(temporary.c_str(), DL_VERSION_R12);
    if (!dw || dw->openFailed()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw FileError("cannot write " + file.string() + ": cannot create " + temporary.string());
    }
    write_tables(dxf, *dw);

    dw->sectionBlocks();
    for (size_t k = 0; k < pieces.size(); ++k) {
      const CuttingPiece& piece = pieces[k];
      const Panel& panel = pattern.panels[k];
      const std::string& name = names[k];
      dxf.writeBlock(*dw, DL_BlockData(name, 0, 0, 0, 0));
      polyline(dxf, *dw, piece.cut_line, kBoundary);
      points(dxf, *dw, piece.cut_line);
      if (options.seam_allowance_cm > 0 || options.hem_allowance_cm > 0) {
        polyline(dxf, *dw, piece.sew_line, kSewLine);
        points(dxf, *dw, piece.sew_line);
      }
      for (const Notch& n : piece.notches) line(dxf, *dw, n.at, n.at + n.inward * options.notch_depth_cm, kNotches);
      line(dxf, *dw, piece.grain_start, piece.grain_end, kGrainLine);
      const Eigen::Vector2d at = (piece.grain_start + piece.grain_end) / 2 + Eigen::Vector2d(kTextCm, 0);
      text(dxf, *dw, at, "Piece Name: " + plain(piece.name), kBoundary);
      text(dxf, *dw, at - Eigen::Vector2d(0, 1.5 * kTextCm), "Quantity: 1", kBoundary);
      if (!panel.panel_class.empty())
        text(dxf, *dw, at - Eigen::Vector2d(0, 3 * kTextCm), "Category: " + plain(panel.panel_class), kBoundary);
      dxf.writeEndBlock(*dw, name);
    }
    dw->sectionEnd();

    dw->sectionEntities();
    double x = 0, top = 0;
    for (size_t k = 0; k < pieces.size(); ++k) {
      const CuttingPiece& piece = pieces[k];
      Eigen::Vector2d low = piece.cut_line.front().at, high = low;
      for (const auto& p : piece.cut_line) low = low.cwiseMin(p.at), high = high.cwiseMax(p.at);
      const Eigen::Vector2d place(x - low.x(), -low.y());
      dxf.writeInsert(*dw, DL_InsertData(names[k], place.x() * kMm, place.y() * kMm, 0, 1, 1, 1, 0, 1, 1, 0, 0),
                      on(kBoundary));
      x += high.x() - low.x() + kGapCm;
      top = std::max(top, high.y() - low.y());
    }
    const Eigen::Vector2d style(0, top + 3 * kTextCm);
    text(dxf, *dw, style, "Style Name: " + plain(pattern.name.empty() ? "pattern" : pattern.name), kBoundary);
    text(dxf, *dw, style + Eigen::Vector2d(0, 1.5 * kTextCm), "Units: METRIC", kBoundary);
    dw->sectionEnd();
    dw->dxfEOF();
    dw->close();
  }
  if (!ends_with_eof(temporary)) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw FileError("cannot write " + file.string() + ": the file came out incomplete (a full disk, or a file size limit?)");
  }
  commit_file_atomic(temporary, file);
}

}  // namespace nt
