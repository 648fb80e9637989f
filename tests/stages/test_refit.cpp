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

#include <limits>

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
  EXPECT_EQ(p.warnings[0].text.rfind("refit: the pattern cannot be sewn: stitch gap ", 0), 0u) << p.warnings[0].text;
  EXPECT_NE(p.warnings[0].text.find("(widest at stitch "), std::string::npos) << p.warnings[0].text;
  EXPECT_EQ(p.metadata.at("refit.sewn"),
            "no: " + p.warnings[0].text.substr(std::string("refit: the pattern cannot be sewn: ").size()));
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
  EXPECT_EQ(p.warnings[0].text,
            "refit: the pattern cannot be sewn: panel 'skirt_front': its sampled outline crosses itself "
            "and cannot be meshed");
  Packet strict = skirt_packet();
  std::swap(strict.pattern->find("skirt_front")->vertices[1], strict.pattern->find("skirt_front")->vertices[2]);
  EXPECT_THROW(refit("must_sew: true").run(strict), StageError);
}

// The skirt as pcl.align leaves a scan from a scanner's frame: the mesh and
// the pattern in the networks' frame (centred), and to_training saying how
// the scan got there, for scanner = R * body * cm_to_unit + offset.
Packet skirt_from_a_scanner(const Eigen::Matrix3d& r, double cm_to_unit, const Eigen::Vector3d& offset) {
  Packet p = skirt_packet();
  const Eigen::RowVector3f mean = p.mesh->vertices.colwise().mean();
  p.mesh->vertices.rowwise() -= mean;
  const Eigen::Vector3d centroid = mean.transpose().cast<double>();
  move_pattern(*p.pattern, Eigen::Matrix3d::Identity(), -centroid);
  Eigen::Affine3d to_training = Eigen::Affine3d::Identity();
  to_training.linear() = r.transpose() / cm_to_unit;
  to_training.translation() = -r.transpose() * offset / cm_to_unit - centroid;
  p.to_training = to_training.matrix();
  return p;
}

// Z up (R takes +Y to +Z), in metres, (2, 3, 0.5) m off the origin.
Packet skirt_from_a_z_up_scanner() {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return skirt_from_a_scanner(r, 0.01, Eigen::Vector3d(2, 3, 0.5));
}

TEST(Refit, AGarmentFromAScannersFrameIsCheckedWhereItFitsTheBody) {
  Packet p = skirt_from_a_z_up_scanner();
  refit("").run(p);
  EXPECT_EQ(p.metadata.at("refit.placed").rfind("on the body: ", 0), 0u) << p.metadata.at("refit.placed");
  EXPECT_EQ(p.metrics.at("refit.sewn"), 1) << p.metadata.at("refit.sewn");
  EXPECT_LT(p.metrics.at("refit.chamfer_cm"), 1.5);  // as close as in the body's own frame
  EXPECT_EQ(p.metrics.count("refit.fit_off_given_cm"), 0u);  // turned: no distance between the frames to give
  // Draped where the scanner put it, it falls: the check before it could place.
  Packet as_given = skirt_from_a_z_up_scanner();
  refit("place: as_given").run(as_given);
  EXPECT_EQ(as_given.metadata.at("refit.placed"), "as given (place: as_given)");
  EXPECT_EQ(as_given.metrics.at("refit.sewn"), 0);
  EXPECT_NE(as_given.metadata.at("refit.sewn").find("fell to the floor"), std::string::npos)
      << as_given.metadata.at("refit.sewn");
}

TEST(Refit, AnUprightGarmentIsCheckedAsGivenOnlyWhereItLiesOnTheBody) {
  // In the body's frame, auto keeps the input's own placement ...
  Packet plain = skirt_packet();
  refit("").run(plain);
  EXPECT_EQ(plain.metadata.at("refit.placed"), "as given (the input lies on the body)");
  EXPECT_LT(plain.metrics.at("refit.fit_off_given_cm"), 2.0);
  // ... and on_body finds the same place by itself.
  Packet fitted = skirt_packet();
  refit("place: on_body").run(fitted);
  EXPECT_EQ(fitted.metadata.at("refit.placed").rfind("on the body: ", 0), 0u);
  EXPECT_EQ(fitted.metrics.at("refit.sewn"), 1) << fitted.metadata.at("refit.sewn");
  EXPECT_NEAR(fitted.metrics.at("refit.chamfer_cm"), plain.metrics.at("refit.chamfer_cm"), 0.5);
  // Upright, in cm, but 2.5 m off to the side and 1 m up: far from the body,
  // where every point costs the most there is, whatever the fit costs.
  Packet far = skirt_from_a_scanner(Eigen::Matrix3d::Identity(), 1, Eigen::Vector3d(250, 100, -40));
  refit("").run(far);
  EXPECT_EQ(far.metadata.at("refit.placed").rfind("on the body: ", 0), 0u) << far.metadata.at("refit.placed");
  EXPECT_GT(far.metrics.at("refit.fit_off_given_cm"), 200);
  EXPECT_EQ(far.metrics.at("refit.sewn"), 1) << far.metadata.at("refit.sewn");
  EXPECT_LT(far.metrics.at("refit.chamfer_cm"), 1.5);
  // So is a garment that fits the body nowhere well (the skirt made 1.8
  // times larger): far away, it costs hardly more than where it fits best,
  // and is still not taken to lie on the body.
  Packet loose = skirt_from_a_scanner(Eigen::Matrix3d::Identity(), 1, Eigen::Vector3d(250, 100, -40));
  loose.mesh->vertices *= 1.8f;
  refit("").run(loose);
  EXPECT_GT(loose.metrics.at("refit.fit_cost_cm"), 5.0);  // within 1 of the most a point costs (6)
  EXPECT_EQ(loose.metadata.at("refit.placed").rfind("on the body: ", 0), 0u) << loose.metadata.at("refit.placed");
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
  // No points, or a point that is not a number, cannot be placed.
  EXPECT_THROW(synth::fit_on_body(Eigen::MatrixX3f(0, 3), field), std::invalid_argument);
  Eigen::MatrixX3f broken = Eigen::MatrixX3f::Zero(10, 3);
  broken(4, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(synth::fit_on_body(broken, field), std::invalid_argument);
}

}  // namespace
}  // namespace nt
