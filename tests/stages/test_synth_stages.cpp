// SPDX-License-Identifier: BSD-3-Clause
// The stages over the generator, as stages: a design sampled from a type and
// seed, scan imitation of a packet's mesh, and a sample written in the
// dataset's layout; on io.faux shapes and the shipped garment types.
#include "../pipeline/fake_stages.hpp"
#include "garment/mesh_io.hpp"
#include "garment/specification.hpp"
#include "pipeline/config.hpp"
#include "pipeline/pipeline.hpp"
#include "stages/builtin.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace nt {
namespace {

const fs::path data = NT_TEST_DATA_DIR;
const fs::path root = data.parent_path().parent_path();
const std::string cache = (fs::temp_directory_path() / "nt_test_body_cache").string();

Pipeline pipeline(const std::string& yaml, Data given = Data::None) {
  return test::pipeline_of(yaml, data.string(), given);
}

using test::run_error;

Packet design_packet(const std::string& type, std::uint64_t seed) {
  Packet p;
  p.id = type + "_7/" + type + "_00007";
  p.design = Design{type, seed};
  return p;
}

TEST(SynthStages, SampleDesignIsTheTypesPatternForItsSeed) {
  const Pipeline p = pipeline(
      "pipeline:\n  - stage: synth.sample_design\n    with: {types: " + (root / "configs/synth/types").string() + "}\n",
      Data::Design);
  Packet a = design_packet("tee", 11), again = design_packet("tee", 11), other = design_packet("tee", 12);
  p.run(a), p.run(again), p.run(other);
  ASSERT_TRUE(a.truth.has_value());
  EXPECT_EQ(a.truth->name, "tee_00007");
  std::set<std::string> classes;
  for (const Panel& panel : a.truth->panels) classes.insert(panel.panel_class);
  EXPECT_TRUE(classes.count("top_front") && classes.count("top_back")) << a.truth->panels.size() << " panels";
  EXPECT_TRUE(*a.truth == *again.truth);
  EXPECT_FALSE(*a.truth == *other.truth);  // another seed, other measurements
  Packet unknown = design_packet("cape", 1);
  EXPECT_NE(run_error(p, unknown).find("synth.sample_design: no garment type \"cape\" in "), std::string::npos)
      << run_error(p, unknown);
}

TEST(SynthStages, ScanImitationKeepsWhatACameraSees) {
  // A small box inside the chest: the body hides all of it. Without the body
  // it is in sight, but for some faces underneath, which look out through the
  // camera box's open bottom.
  const std::string ball =
      "pipeline:\n  - stage: io.faux\n    with: {size: [6, 6, 6], center: [0, 125, 0]}\n"
      "  - stage: noise.scan_imitation\n    with: {cache: " +
      cache;
  Packet hidden;
  hidden.id = "ball";
  EXPECT_NE(run_error(pipeline(ball + "}\n"), hidden).find("noise.scan_imitation: scan imitation removed every face"),
            std::string::npos)
      << run_error(pipeline(ball + "}\n"), hidden);
  Packet seen;
  seen.id = "ball";
  pipeline(ball + ", occlude_body: false}\n").run(seen);
  const std::string kept = seen.metadata.at("scan_imitation_kept_faces");
  ASSERT_EQ(kept.substr(kept.find('/')), "/3072");
  EXPECT_GT(std::stoi(kept), 0.97 * 3072) << kept;
  EXPECT_EQ(seen.mesh->faces.rows(), std::stoi(kept));
}

TEST(SynthStages, ScanImitationOptionsAreChecked) {
  try {
    pipeline("pipeline:\n  - stage: noise.scan_imitation\n    with: {rays: 4, min_visible: 5, occlude_body: false}\n",
             Data::Mesh);
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("min_visible (5) exceeds rays (4)"), std::string::npos) << e.what();
  }
}

TEST(SynthStages, WriteSampleWritesTheDatasetLayout) {
  Packet packet;
  packet.id = "box_1/box_00000";
  packet.output_dir = test::temp_dir("write_sample");
  packet.truth = read_specification(root / "examples/tee/specification.json");
  Packet labelled = packet;
  pipeline("pipeline:\n  - stage: io.faux\n    with: {shape: box, size: [30, 40, 20], center: [0, 125, 0]}\n",
           Data::Truth)
      .run(labelled);
  labelled.mesh->label_names = {"top_front"};
  labelled.mesh->labels.assign(size_t(labelled.mesh->vertices.rows()), 0);
  pipeline("pipeline:\n  - stage: synth.write_sample\n    with: {cache: " + cache + "}\n", Data::Truth | Data::Mesh)
      .run(labelled);
  const fs::path dir = labelled.output_dir;
  const Pattern written = read_specification(dir / "specification.json");
  ASSERT_EQ(written.panels.size(), labelled.truth->panels.size());
  for (size_t i = 0; i < written.panels.size(); ++i) EXPECT_EQ(written.panels[i].name, labelled.truth->panels[i].name);
  EXPECT_EQ(written.stitches.size(), labelled.truth->stitches.size());
  const TriangleMesh sim = read_obj(dir / "box_00000_sim.obj");
  EXPECT_EQ(sim.vertices.rows(), labelled.mesh->vertices.rows());
  EXPECT_EQ(sim.faces.rows(), labelled.mesh->faces.rows());
  EXPECT_EQ(read_segmentation_labels(dir / "box_00000_sim_segmentation.txt").size(), size_t(sim.vertices.rows()));
  // The box sits around the chest: the body hides none of its outside, and
  // the scan imitation keeps its faces with their labels.
  const TriangleMesh scan = read_obj(dir / "box_00000_scan_imitation.obj");
  EXPECT_GT(scan.faces.rows(), 0);
  EXPECT_LE(scan.faces.rows(), sim.faces.rows());
  EXPECT_EQ(read_segmentation_labels(dir / "box_00000_scan_imitation_segmentation.txt").size(),
            size_t(scan.vertices.rows()));
  std::ifstream svg(dir / "box_00000_pattern.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("sleeve_lf"), std::string::npos);  // the panels are drawn with their names
}

}  // namespace
}  // namespace nt
