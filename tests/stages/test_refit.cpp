// SPDX-License-Identifier: BSD-3-Clause
// post.refit, the fit check: a pattern that sews drapes close to the garment
// it was made from; one that does not says why.
#include "skirt_example.hpp"
#include "garment/mesh_sampling.hpp"
#include "garment/placement.hpp"
#include "garment/specification.hpp"
#include "pipeline/config.hpp"
#include "pipeline/pipeline.hpp"
#include "stages/builtin.hpp"
#include "scan/scan_io.hpp"
#include "synth/body_fit.hpp"
#include "synth/body_model.hpp"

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

// The skirt as pcl.align leaves a scan from a scanner's frame: Z up, in
// metres, and (2, 3, 0.5) m off the origin. The mesh and the pattern are in
// the networks' frame (centred), and to_training says how the scan got there.
Packet skirt_from_a_scanner() {
  Packet p = skirt_packet();
  const Eigen::RowVector3f mean = p.mesh->vertices.colwise().mean();
  p.mesh->vertices.rowwise() -= mean;
  const Eigen::Vector3d centroid = mean.transpose().cast<double>();
  move_pattern(*p.pattern, Eigen::Matrix3d::Identity(), -centroid);
  // scanner = R * body / 100 + offset, with R taking +Y (up) to +Z.
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Vector3d offset(2, 3, 0.5);
  Eigen::Affine3d to_training = Eigen::Affine3d::Identity();
  to_training.linear() = 100 * r.transpose();
  to_training.translation() = -100 * r.transpose() * offset - centroid;
  p.to_training = to_training.matrix();
  return p;
}

TEST(Refit, AGarmentFromAScannersFrameIsCheckedWhereItFitsTheBody) {
  Packet p = skirt_from_a_scanner();
  refit("").run(p);
  EXPECT_EQ(p.metadata.at("refit.placed").rfind("on the body: ", 0), 0u) << p.metadata.at("refit.placed");
  EXPECT_EQ(p.metrics.at("refit.sewn"), 1) << p.metadata.at("refit.sewn");
  EXPECT_LT(p.metrics.at("refit.chamfer_cm"), 1.5);  // as close as in the body's own frame
  // Draped where the scanner put it, it falls: the check before it could place.
  Packet as_given = skirt_from_a_scanner();
  refit("place: as_given").run(as_given);
  EXPECT_EQ(as_given.metrics.at("refit.sewn"), 0);
  EXPECT_NE(as_given.metadata.at("refit.sewn").find("fell to the floor"), std::string::npos)
      << as_given.metadata.at("refit.sewn");
  // In the body's frame, auto keeps the input's own placement.
  Packet plain = skirt_packet();
  refit("").run(plain);
  EXPECT_EQ(plain.metadata.at("refit.placed"), "as given (the input lies on the body)");
  EXPECT_LT(plain.metrics.at("refit.fit_off_given_cm"), 2.0);
}

TEST(BodyFit, FindsWhereAGarmentWasWornFromItsSurfaceAlone) {
  const synth::DistanceField& field = synth::body_model({}, test::body_cache()).field;
  for (const char* example : {"skirt_4_panels", "tee", "pants_straight_sides", "jacket"}) {
    const fs::path file = sample.parent_path() / example / (std::string(example) + "_scan.obj");
    const Eigen::MatrixX3f worn = sample_surface(*read_scan(file).mesh, 2000, 7).points;
    // From far away (a metre off on every axis), the shift that puts it back.
    const Eigen::RowVector3f away(100, -100, 100);
    const synth::BodyFit fit = synth::fit_on_body((worn.rowwise() + away).eval(), field);
    EXPECT_LT((fit.shift.cast<float>() + away.transpose()).norm(), 1.5f) << example << ": " << fit.shift.transpose();
    EXPECT_LT(fit.inside_share, 0.02) << example;
    // Where it was worn costs about what the best fit does; 5 cm lower or to
    // the side costs clearly more.
    const double worn_cost = synth::body_fit_at(worn, field, Eigen::Vector3d::Zero()).cost;
    EXPECT_LT(worn_cost, fit.cost + 0.3) << example;
    for (const Eigen::Vector3d& off : {Eigen::Vector3d(0, -5, 0), Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(0, 0, -5)})
      EXPECT_GT(synth::body_fit_at(worn, field, off).cost, worn_cost + 0.5) << example << " moved by " << off.transpose();
  }
}

}  // namespace
}  // namespace nt
