// SPDX-License-Identifier: BSD-3-Clause
// post.refit, the fit check: a pattern that sews drapes close to the garment
// it was made from; one that does not says why.
#include "skirt_example.hpp"
#include "garment/specification.hpp"
#include "pipeline/config.hpp"
#include "pipeline/pipeline.hpp"
#include "stages/builtin.hpp"
#include "scan/scan_io.hpp"

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace nt {
namespace {

const fs::path data = NT_TEST_DATA_DIR;
const fs::path sample = test::skirt_example;  // a generated garment

Pipeline refit(const std::string& with) {
  link_builtin_stages();
  return Pipeline::from_config(parse_yaml("pipeline:\n  - stage: post.refit\n    with: {cache: " + test::body_cache() +
                                              (with.empty() ? "" : ", " + with) + "}\n",
                                          "test.yaml", data.string()),
                               {}, Data::Mesh | Data::Panels | Data::Stitches);
}

// The skirt as a prediction of itself, with its scan imitation as the input.
Packet skirt_packet() {
  Packet p = test::skirt_input("refit");
  p.pattern = read_specification(sample / "specification.json");
  return p;
}

TEST(Refit, APatternDrapesCloseToTheGarmentItWasMadeFrom) {
  Packet p = skirt_packet();
  refit("").run(p);
  EXPECT_EQ(p.metrics.at("refit.sewn"), 1);
  EXPECT_EQ(p.metadata.at("refit.sewn"), "yes");
  EXPECT_EQ(p.metadata.at("note.refit").rfind("refit: sewn, ", 0), 0u) << p.metadata.at("note.refit");
  EXPECT_TRUE(p.warnings.empty());
  // The same simulator on the same pattern; the scan sees the outside only.
  EXPECT_LT(p.metrics.at("refit.input_to_draped_cm"), 1.0);
  EXPECT_LT(p.metrics.at("refit.chamfer_cm"), 1.5);
  EXPECT_EQ(p.pattern->stitches.size(), 8u);

  // Moved 30 cm up, it no longer lies where the input does.
  Packet lifted = skirt_packet();
  for (auto& panel : lifted.pattern->panels) panel.translation.y() += 30;
  refit("").run(lifted);
  EXPECT_GT(lifted.metrics.at("refit.chamfer_cm"), 5.0);
}

TEST(Refit, APatternThatCannotBeSewnSaysWhy) {
  // The front's hem (edge 0) sewn to the back's waist (edge 3): a wrong
  // stitch that cannot close.
  Packet p = skirt_packet();
  p.pattern->stitches.push_back({{"skirt_front", 0}, {"skirt_back", 3}});
  refit("").run(p);
  EXPECT_EQ(p.metrics.at("refit.sewn"), 0);
  EXPECT_EQ(p.pattern->stitches.size(), 9u);  // the pattern is left as it was
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0].rfind("refit: the pattern cannot be sewn: stitch gap ", 0), 0u) << p.warnings[0];
  EXPECT_NE(p.warnings[0].find("(widest at stitch "), std::string::npos) << p.warnings[0];
  EXPECT_EQ(p.metadata.at("refit.sewn"),
            "no: " + p.warnings[0].substr(std::string("refit: the pattern cannot be sewn: ").size()));
  EXPECT_GT(p.metrics.at("refit.chamfer_cm"), 2.0);  // crumpled
  // must_sew makes it the input's failure.
  Packet strict = skirt_packet();
  strict.pattern->stitches.push_back({{"skirt_front", 0}, {"skirt_back", 3}});
  EXPECT_THROW(refit("must_sew: true").run(strict), StageError);
}

TEST(Refit, APanelThatCannotBeMeshedIsAPatternThatCannotBeSewn) {
  // The front's outline folded over itself: two vertices swapped.
  Packet p = skirt_packet();
  Panel& front = *p.pattern->find("skirt_front");
  std::swap(front.vertices[1], front.vertices[2]);
  refit("").run(p);  // a warning, not the input's failure
  EXPECT_EQ(p.metrics.at("refit.sewn"), 0);
  EXPECT_EQ(p.metrics.count("refit.chamfer_cm"), 0u);  // nothing was draped to measure
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0],
            "refit: the pattern cannot be sewn: panel 'skirt_front': its sampled outline crosses itself "
            "and cannot be meshed");
  Packet strict = skirt_packet();
  std::swap(strict.pattern->find("skirt_front")->vertices[1], strict.pattern->find("skirt_front")->vertices[2]);
  EXPECT_THROW(refit("must_sew: true").run(strict), StageError);
}

}  // namespace
}  // namespace nt
