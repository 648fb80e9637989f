// SPDX-License-Identifier: BSD-3-Clause
// Tiled PDF: rendered with poppler's pdftoppm at a known resolution, the test
// square measures 10 cm x 5 cm; the pages are the paper's size and as many as
// the tiling says, plus the overview.
#include "cutting/pdf.hpp"

#include "garment/specification.hpp"
#include "../garment/test_support.hpp"

#include <cstdio>
#include <fstream>
#include <regex>

namespace nt {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = fs::path(NT_TEST_DATA_DIR) / ".." / ".." / "examples";

std::string output_of(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return "";
  std::string text;
  char chunk[4096];
  for (size_t n; (n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0;) text.append(chunk, n);
  EXPECT_EQ(::pclose(pipe), 0) << command;
  return text;
}

struct Gray {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
  unsigned char at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
};

// pdftoppm -gray writes a binary PGM (P5).
Gray read_pgm(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string magic;
  int most = 0;
  Gray g;
  in >> magic >> g.width >> g.height >> most;
  in.get();
  g.pixels.resize(size_t(g.width) * size_t(g.height));
  in.read(reinterpret_cast<char*>(g.pixels.data()), std::streamsize(g.pixels.size()));
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(most, 255);
  return g;
}

TEST(Pdf, TheTestSquareMeasuresTenByFiveCentimetresWhenRendered) {
  test::ScratchDir dir;
  const Pattern pattern = read_specification(kExamples / "jacket" / "specification.json");
  for (const char* paper : {"a4", "letter"}) {
    SCOPED_TRACE(paper);
    PdfOptions options;
    options.paper = paper;
    const fs::path file = dir.path() / (std::string(paper) + ".pdf");
    const PdfTiling tiling = write_tiled_pdf(pattern, CuttingOptions{}, options, file);

    const std::string info = output_of("pdfinfo " + file.string());
    std::smatch pages, size;
    ASSERT_TRUE(std::regex_search(info, pages, std::regex(R"(Pages:\s+(\d+))")));
    ASSERT_TRUE(std::regex_search(info, size, std::regex(R"(Page size:\s+([0-9.]+) x ([0-9.]+) pts)")));
    const double width_pt = std::string(paper) == "a4" ? 595.276 : 612, height_pt = std::string(paper) == "a4" ? 841.89 : 792;
    EXPECT_NEAR(std::stod(size[1]), width_pt, 0.01);
    EXPECT_NEAR(std::stod(size[2]), height_pt, 0.01);
    // Every tile, and the overview; the jacket is larger than one page.
    EXPECT_GT(tiling.rows * tiling.columns, 1);
    EXPECT_EQ(std::stoi(pages[1]), tiling.printed + 1);
    EXPECT_LE(tiling.printed, tiling.rows * tiling.columns);

    constexpr int kDpi = 200;
    const fs::path stem = dir.path() / paper;
    output_of("pdftoppm -gray -r " + std::to_string(kDpi) + " -f 1 -l 1 " + file.string() + " " + stem.string());
    fs::path page;
    for (const auto& entry : fs::directory_iterator(dir.path()))
      if (entry.path().extension() == ".pgm" && entry.path().filename().string().rfind(paper, 0) == 0) page = entry.path();
    ASSERT_FALSE(page.empty());
    const Gray g = read_pgm(page);
    EXPECT_NEAR(g.width, width_pt / 72 * kDpi, 1.0);
    // The square is the first row from the top with a long dark run; its
    // height, the dark run down its middle column.
    int top = -1, left = 0, run = 0;
    for (int y = 0; y < g.height && top < 0; ++y)
      for (int x = 0, start = 0; x < g.width; ++x) {
        if (g.at(x, y) >= 48) {
          start = x + 1;
          continue;
        }
        if (x + 1 - start > run) run = x + 1 - start, left = start;
        if (run > kDpi) top = y;  // over 2.54 cm long: no letter is
      }
    ASSERT_GE(top, 0);
    int width = 0;
    while (left + width < g.width && g.at(left + width, top + 2) < 48) ++width;
    int height = 0;
    while (top + height < g.height && g.at(left + width / 2, top + height) < 48) ++height;
    const double cm = kDpi / 2.54;
    EXPECT_NEAR(width / cm, 10.0, 10.0 * 0.005);
    EXPECT_NEAR(height / cm, 5.0, 5.0 * 0.005);
    fs::remove(page);
  }
}

TEST(Pdf, TilesOverlapAndCoverTheSheet) {
  PdfOptions options;  // A4: 19 x 27.7 cm printable, 1.5 cm overlap
  PdfTiling t = pdf_tiling(19.0, 27.7, options);
  EXPECT_EQ(t.columns, 1);
  EXPECT_EQ(t.rows, 1);
  t = pdf_tiling(19.01, 27.7, options);
  EXPECT_EQ(t.columns, 2);
  t = pdf_tiling(19 + 17.5 + 17.5, 27.7 + 26.2, options);  // exactly three columns and two rows
  EXPECT_EQ(t.columns, 3);
  EXPECT_EQ(t.rows, 2);
  options.paper = "a3";
  EXPECT_THROW(pdf_tiling(10, 10, options), std::invalid_argument);
  options.paper = "a4";
  options.margin_cm = 12;
  EXPECT_THROW(pdf_tiling(10, 10, options), std::invalid_argument);
}

}  // namespace
}  // namespace nt
