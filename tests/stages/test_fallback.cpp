// SPDX-License-Identifier: BSD-3-Clause
// post.fallback: where post.refit found that a pattern cannot be sewn, the
// first alternative whose pattern sews replaces it; a pattern that sews, or
// one no alternative betters, stays.
#include "skirt_example.hpp"
#include "pipeline/registry.hpp"

#include <gtest/gtest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <atomic>

namespace fs = std::filesystem;

namespace nt {
namespace {

const fs::path sample = test::skirt_example;  // a generated garment

// The skirt's own pattern as the prediction, with the front's hem (edge 0)
// sewn to the back's waist (edge 3) where `broken`: a stitch that cannot close.
// Or the tee example's pattern, which sews but drapes far from the skirt
// (broken: the front's edge 0 sewn to the right back sleeve's edge 2).
void predict_skirt(Packet& p, bool broken, bool tee) {
  p.pattern = read_specification(tee ? sample.parent_path() / "tee/specification.json" : sample / "specification.json");
  if (broken && tee) p.pattern->stitches.push_back({{"top_front", 0}, {"sleeve_rb", 2}});
  if (broken && !tee) p.pattern->stitches.push_back({{"skirt_front", 0}, {"skirt_back", 3}});
}

// test.predict_skirt: a stand-in for a model's stages.
class PredictSkirt : public Stage {
  bool broken_ = false;
  bool tee_ = false;
  std::vector<std::string> relabel_;
  void declare(Params& p) override {
    p.add("broken", &broken_, false, "Add a stitch that cannot close");
    p.add("tee", &tee_, false, "Predict the tee example's pattern instead");
    p.add("relabel", &relabel_, {}, "[panel, class]: that panel read as of that class (its shape and seams kept)");
  }
  Data provides() const override { return Data::Panels | Data::Stitches; }
  void run(Packet& packet) const override {
    predict_skirt(packet, broken_, tee_);
    if (relabel_.size() == 2) packet.pattern->find(relabel_[0])->panel_class = relabel_[1];
    packet.warnings.push_back({name(), "panel skirt_front did not close; an edge was added"});  // as nn.decode_panels says
  }
};
NT_REGISTER_STAGE(PredictSkirt, "test.predict_skirt", "The skirt example's pattern as a prediction");

// test.warn: a stage before the prediction with something to say.
class Warn : public Stage {
  std::string text_;
  void declare(Params& p) override { p.add("text", &text_, std::string(), "The warning"); }
  void run(Packet& packet) const override { packet.warnings.push_back({name(), text_}); }
};
NT_REGISTER_STAGE(Warn, "test.warn", "Add a warning");

// test.count: counts the packets it sees (how often an alternative predicts).
std::atomic<int> counted{0};
class Count : public Stage {
  void declare(Params&) override {}
  void run(Packet&) const override { ++counted; }
};
NT_REGISTER_STAGE(Count, "test.count", "Count the packets");

Packet skirt_packet() { return test::skirt_input("fallback"); }
std::string cache() { return test::body_cache(); }

// A folder of fallback configs: the skirt that cannot be sewn and the one that
// can, the tee (that sews, and that cannot be sewn), the skirt counted, a tee
// whose fit check throws, and one without a fit check.
fs::path fallback_configs() {
  const fs::path dir = test::temp_dir("fallback_configs");
  const std::string refit = "  - stage: post.refit\n    with: {cache: " + cache() + "}\n";
  test::write_text(dir / "broken.yaml", "pipeline:\n  - stage: test.predict_skirt\n    with: {broken: true}\n" + refit);
  test::write_text(dir / "good.yaml", "pipeline:\n  - stage: test.predict_skirt\n" + refit);
  test::write_text(dir / "no_check.yaml", "pipeline:\n  - stage: test.predict_skirt\n");
  test::write_text(dir / "tee.yaml", "pipeline:\n  - stage: test.predict_skirt\n    with: {tee: true}\n" + refit);
  test::write_text(dir / "tee_broken.yaml",
                   "pipeline:\n  - stage: test.predict_skirt\n    with: {tee: true, broken: true}\n" + refit);
  test::write_text(dir / "tee_noisy.yaml", "pipeline:\n  - stage: noise.gaussian\n    with: {sigma: 1, seed: 3}\n"
                                           "  - stage: test.predict_skirt\n    with: {tee: true}\n" + refit);
  test::write_text(dir / "relabelled.yaml",
                   "pipeline:\n  - stage: test.predict_skirt\n    with: {relabel: [skirt_left, top_front_left]}\n" + refit);
  test::write_text(dir / "counted.yaml", "pipeline:\n  - stage: test.predict_skirt\n  - stage: test.count\n" + refit);
  test::write_text(dir / "failing.yaml", "pipeline:\n  - stage: test.predict_skirt\n    with: {tee: true, broken: true}\n"
                                         "  - stage: post.refit\n    with: {must_sew: true, cache: " + cache() + "}\n");
  return dir;
}

Pipeline checked(const std::string& first, const std::string& fallbacks, const fs::path& dir,
                 const std::string& choose = "first_sewn", int second_opinions = 1, const std::string& extra_options = "") {
  return test::pipeline_of("pipeline:\n  - stage: test.predict_skirt\n    with: {" + first +
                               "}\n  - stage: post.refit\n    with: {cache: " + cache() +
                               "}\n  - stage: post.fallback\n    with: {choose: " + choose + ", second_opinions: " +
                               std::to_string(second_opinions) + ", pipelines: [" + fallbacks + "]" + extra_options + "}\n",
                           dir.string(), Data::Mesh);
}
Pipeline checked_skirt(bool broken, const std::string& fallbacks, const fs::path& dir) {
  return checked(broken ? "broken: true" : "broken: false", fallbacks, dir);
}

TEST(Fallback, APatternThatCannotBeSewnIsReplacedByTheFirstAlternativeThatSews) {
  const fs::path dir = fallback_configs();
  Packet p = skirt_packet();
  checked_skirt(true, "broken.yaml, good.yaml", dir).run(p);
  EXPECT_EQ(p.metrics.at("refit.sewn"), 1);
  EXPECT_EQ(p.metadata.at("refit.sewn"), "yes");
  EXPECT_EQ(p.pattern->stitches.size(), 8u);  // the good pattern, not the broken one's 9
  EXPECT_EQ(fs::path(p.metadata.at("fallback")).filename(), "good.yaml");
  EXPECT_LT(p.metrics.at("refit.chamfer_cm"), 1.5);
  // The first prediction's warnings went with it; the kept one's came along.
  ASSERT_EQ(p.warnings.size(), 1u) << p.warnings[0].text;
  EXPECT_EQ(p.warnings[0].text, "panel skirt_front did not close; an edge was added");
}

TEST(Fallback, APatternThatSewsIsKeptAndAnUnsewableOneWithoutBetterStays) {
  const fs::path dir = fallback_configs();
  Packet fine = skirt_packet();
  checked_skirt(false, "broken.yaml", dir).run(fine);
  EXPECT_EQ(fine.metadata.at("fallback"), "not needed");
  EXPECT_EQ(fine.pattern->stitches.size(), 8u);
  EXPECT_EQ(fine.metrics.at("refit.sewn"), 1);

  Packet bad = skirt_packet();
  checked_skirt(true, "broken.yaml", dir).run(bad);
  EXPECT_EQ(bad.metrics.at("refit.sewn"), 0);
  EXPECT_EQ(bad.pattern->stitches.size(), 9u);
  EXPECT_EQ(bad.metadata.at("fallback"), "none sews: broken.yaml cannot be sewn either");
  ASSERT_EQ(bad.warnings.size(), 3u);
  EXPECT_EQ(bad.warnings[1].text.rfind("refit: the pattern cannot be sewn: ", 0), 0u) << bad.warnings[1].text;
  EXPECT_EQ(bad.warnings[2].text.rfind("fallback: no alternative pattern sews (broken.yaml cannot be sewn either)", 0), 0u)
      << bad.warnings[2].text;
}

TEST(Fallback, ClosestKeepsTheSewnPatternThatDrapesNearestToTheInput) {
  const fs::path dir = fallback_configs();
  // The first pattern, a tee's, sews (first_sewn keeps it) but drapes far
  // from the skirt: the alternative's skirt is kept.
  Packet first = skirt_packet();
  checked("tee: true", "good.yaml", dir).run(first);
  EXPECT_EQ(first.metadata.at("fallback"), "not needed");
  const double tee_cm = first.metrics.at("refit.chamfer_cm");
  EXPECT_GT(tee_cm, 5.0);
  Packet p = skirt_packet();
  checked("tee: true", "broken.yaml, good.yaml", dir, "closest").run(p);
  EXPECT_EQ(fs::path(p.metadata.at("fallback")).filename(), "good.yaml");
  EXPECT_EQ(p.metadata.at("note.fallback").rfind("fallback: good.yaml's pattern drapes closest to the input (", 0), 0u)
      << p.metadata.at("note.fallback");
  EXPECT_EQ(p.pattern->panels.size(), 4u);
  EXPECT_EQ(p.pattern->stitches.size(), 8u);
  EXPECT_LT(p.metrics.at("refit.chamfer_cm"), 1.5);
  // The other way round the first one stays.
  Packet kept = skirt_packet();
  checked("broken: false", "tee.yaml", dir, "closest").run(kept);
  EXPECT_EQ(kept.metadata.at("fallback"), "kept: the first pattern drapes closest to the input");
  EXPECT_LT(kept.metrics.at("refit.chamfer_cm"), 1.5);
}

// Which warnings go with the replaced prediction is decided by the stage that
// gave them (those the alternatives run), not by their words.
TEST(Fallback, TheWarningsOfStagesBeforeThePredictionStay) {
  const fs::path dir = fallback_configs();
  const Pipeline pipeline = test::pipeline_of(
      "pipeline:\n  - stage: test.warn\n    with: {text: \"panel labels: 3 of 5 read\"}\n"
      "  - stage: test.predict_skirt\n    with: {broken: true}\n  - stage: post.refit\n    with: {cache: " +
          cache() + "}\n  - stage: post.fallback\n    with: {pipelines: [good.yaml]}\n",
      dir.string(), Data::Mesh);
  Packet p = skirt_packet();
  pipeline.run(p);
  EXPECT_EQ(fs::path(p.metadata.at("fallback")).filename(), "good.yaml");
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_EQ(p.warnings[0].stage, "test.warn");
  EXPECT_EQ(p.warnings[0].text, "panel labels: 3 of 5 read");
  EXPECT_EQ(p.warnings[1].stage, "test.predict_skirt");  // the kept prediction's, once
  EXPECT_EQ(p.warnings[1].text, "panel skirt_front did not close; an edge was added");
}

TEST(Fallback, DisagreementKeepsTheAlternativeThatReadsOtherClassesWhereItSews) {
  const fs::path dir = fallback_configs();
  // The first pattern, the skirt's, sews; the alternative reads a tee (other
  // panel classes) that sews too: the models disagree, and the tee is kept,
  // though first_sewn would not have asked.
  Packet p = skirt_packet();
  checked("broken: false", "tee.yaml, good.yaml", dir, "disagreement").run(p);
  EXPECT_EQ(fs::path(p.metadata.at("fallback")).filename(), "tee.yaml");
  EXPECT_EQ(p.metadata.at("note.fallback"),
            "fallback: tee.yaml reads other panel classes (+sleeve_lb +sleeve_lf +sleeve_rb +sleeve_rf +top_back "
            "+top_front -skirt_back -skirt_front -skirt_left -skirt_right), and its pattern sews");
  EXPECT_EQ(p.pattern->panels.size(), 6u);
  EXPECT_EQ(p.metrics.at("refit.sewn"), 1);
  EXPECT_GT(p.metrics.at("refit.chamfer_cm"), 5.0);  // the tee's drape, not the skirt's
  ASSERT_EQ(p.warnings.size(), 1u);  // the tee's; the skirt's went with it
  EXPECT_EQ(p.warnings[0].stage, "test.predict_skirt");

  // Where the alternative reads the same classes the first pattern stays.
  Packet same = skirt_packet();
  counted = 0;
  checked("broken: false", "counted.yaml", dir, "disagreement").run(same);
  EXPECT_EQ(same.metadata.at("fallback"), "not needed: counted.yaml reads the same panel classes");
  EXPECT_LT(same.metrics.at("refit.chamfer_cm"), 1.5);
  EXPECT_EQ(counted, 1);

  // Where the first cannot be sewn it is as first_sewn: the alternative that
  // agrees and sews replaces it, predicted once.
  Packet broken = skirt_packet();
  counted = 0;
  checked("broken: true", "counted.yaml", dir, "disagreement").run(broken);
  EXPECT_EQ(fs::path(broken.metadata.at("fallback")).filename(), "counted.yaml");
  EXPECT_EQ(broken.metadata.at("note.fallback"),
            "fallback: the first pattern could not be sewn; counted.yaml's sews");
  EXPECT_EQ(broken.pattern->stitches.size(), 8u);
  EXPECT_EQ(broken.metrics.at("refit.sewn"), 1);
  EXPECT_EQ(counted, 1);
}

TEST(Fallback, ClassesTheReadOutSettlesAreNoDisagreement) {
  const fs::path dir = fallback_configs();
  // The alternative reads the skirt's left panel as a top_front_left: the
  // same shapes and seams, so its pattern sews too. As a disagreement it is
  // kept...
  Packet plain = skirt_packet();
  checked("broken: false", "relabelled.yaml", dir, "disagreement").run(plain);
  EXPECT_EQ(fs::path(plain.metadata.at("fallback")).filename(), "relabelled.yaml");
  EXPECT_EQ(plain.metadata.at("note.fallback"),
            "fallback: relabelled.yaml reads other panel classes (+top_front_left -skirt_left), and its pattern sews");
  EXPECT_EQ(plain.pattern->find("skirt_left")->panel_class, "top_front_left");

  // ...unless every class it differs in is settled: then it reads the same
  // classes, and the first prediction stands.
  Packet settled = skirt_packet();
  checked("broken: false", "relabelled.yaml", dir, "disagreement", 1,
          ", settled_classes: [top_front_left, skirt_left]")
      .run(settled);
  EXPECT_EQ(settled.metadata.at("fallback"),
            "not needed: relabelled.yaml reads the same panel classes but for +top_front_left -skirt_left, which the "
            "read-out settles");
  EXPECT_NE(settled.pattern->find("skirt_left")->panel_class, "top_front_left");
  EXPECT_EQ(settled.metadata.count("note.fallback"), 0u);

  // One settled class of the two is not enough.
  Packet one = skirt_packet();
  checked("broken: false", "relabelled.yaml", dir, "disagreement", 1, ", settled_classes: [top_front_left]").run(one);
  EXPECT_EQ(one.metadata.at("note.fallback"), plain.metadata.at("note.fallback"));

  // Where the first pattern cannot be sewn, the alternative that reads the
  // same classes is the first fallback, as with first_sewn.
  Packet broken = skirt_packet();
  checked("broken: true", "relabelled.yaml", dir, "disagreement", 1, ", settled_classes: [top_front_left, skirt_left]")
      .run(broken);
  EXPECT_EQ(broken.metadata.at("note.fallback"), "fallback: the first pattern could not be sewn; relabelled.yaml's sews");
  EXPECT_EQ(broken.metrics.at("refit.sewn"), 1);

  // Without choose: disagreement the option has nothing to act on: an error.
  try {
    checked("broken: false", "relabelled.yaml", dir, "first_sewn", 1, ", settled_classes: [top_front_left]");
    FAIL() << "settled_classes without disagreement was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("settled_classes is for choose: disagreement (choose is first_sewn)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Fallback, DisagreementKeepsTheFirstPatternWhereTheOtherCannotBeSewnOrFails) {
  const fs::path dir = fallback_configs();
  // Other classes, but a pattern that cannot be sewn: the skirt stays, its warning with it.
  Packet p = skirt_packet();
  checked("broken: false", "tee_broken.yaml", dir, "disagreement").run(p);
  EXPECT_EQ(p.metadata.at("fallback"), "kept: tee_broken.yaml reads other panel classes, but its pattern cannot be sewn");
  EXPECT_EQ(p.pattern->panels.size(), 4u);
  EXPECT_EQ(p.pattern->stitches.size(), 8u);
  EXPECT_LT(p.metrics.at("refit.chamfer_cm"), 1.5);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0].text, "panel skirt_front did not close; an edge was added");

  // A second opinion that throws is said as a warning where the first pattern sews.
  Packet failed = skirt_packet();
  checked("broken: false", "failing.yaml", dir, "disagreement").run(failed);
  EXPECT_EQ(failed.metadata.at("fallback").rfind("kept: failing.yaml failed: ", 0), 0u)
      << failed.metadata.at("fallback");
  ASSERT_EQ(failed.warnings.size(), 2u);
  EXPECT_EQ(failed.warnings[1].stage, "post.fallback");
  EXPECT_EQ(failed.warnings[1].text.rfind("fallback: the second opinion, failing.yaml failed: ", 0), 0u)
      << failed.warnings[1].text;

  // Where the first cannot be sewn either, the next alternative is asked.
  Packet next = skirt_packet();
  counted = 0;
  checked("broken: true", "failing.yaml, counted.yaml", dir, "disagreement").run(next);
  EXPECT_EQ(fs::path(next.metadata.at("fallback")).filename(), "counted.yaml");
  EXPECT_EQ(next.metrics.at("refit.sewn"), 1);
  EXPECT_EQ(counted, 1);
}

TEST(Fallback, MoreSecondOpinionsAreAskedOnlyWhereTheFirstReadsOtherClassesAndCannotBeSewn) {
  const fs::path dir = fallback_configs();
  // The first alternative reads a tee that cannot be sewn; the second reads the
  // skirt again (agrees: passed over); the third reads a tee that sews: kept.
  Packet p = skirt_packet();
  counted = 0;
  checked("broken: false", "tee_broken.yaml, counted.yaml, tee.yaml, good.yaml", dir, "disagreement", 3).run(p);
  EXPECT_EQ(fs::path(p.metadata.at("fallback")).filename(), "tee.yaml");
  EXPECT_EQ(p.metadata.at("note.fallback").rfind("fallback: tee.yaml reads other panel classes (+sleeve_lb ", 0), 0u)
      << p.metadata.at("note.fallback");
  EXPECT_EQ(p.pattern->panels.size(), 6u);
  EXPECT_EQ(p.metrics.at("refit.sewn"), 1);
  EXPECT_EQ(counted, 1);

  // With one second opinion (the default) the others are not asked: the skirt stays.
  Packet one = skirt_packet();
  counted = 0;
  checked("broken: false", "tee_broken.yaml, counted.yaml, tee.yaml", dir, "disagreement").run(one);
  EXPECT_EQ(one.metadata.at("fallback"),
            "kept: tee_broken.yaml reads other panel classes, but its pattern cannot be sewn");
  EXPECT_EQ(one.pattern->panels.size(), 4u);
  EXPECT_EQ(counted, 0);

  // Where the first alternative agrees, the others are not asked either.
  Packet agreed = skirt_packet();
  counted = 0;
  checked("broken: false", "counted.yaml, tee.yaml", dir, "disagreement", 2).run(agreed);
  EXPECT_EQ(agreed.metadata.at("fallback"), "not needed: counted.yaml reads the same panel classes");
  EXPECT_EQ(agreed.pattern->panels.size(), 4u);
  EXPECT_EQ(counted, 1);

  // None of them sews another garment: the kept pattern says what each did.
  Packet none = skirt_packet();
  checked("broken: false", "tee_broken.yaml, good.yaml, tee_broken.yaml", dir, "disagreement", 3).run(none);
  EXPECT_EQ(none.metadata.at("fallback"),
            "kept: tee_broken.yaml reads other panel classes, but its pattern cannot be sewn; good.yaml reads the same "
            "panel classes; tee_broken.yaml reads other panel classes, but its pattern cannot be sewn");
  EXPECT_EQ(none.pattern->panels.size(), 4u);

  // Where the first pattern cannot be sewn, a second opinion that agreed is
  // fit-checked as a fallback from its prediction, not predicted again.
  Packet broken = skirt_packet();
  counted = 0;
  checked("broken: true", "tee_broken.yaml, counted.yaml", dir, "disagreement", 2).run(broken);
  EXPECT_EQ(fs::path(broken.metadata.at("fallback")).filename(), "counted.yaml");
  EXPECT_EQ(broken.metadata.at("note.fallback"), "fallback: the first pattern could not be sewn; counted.yaml's sews");
  EXPECT_EQ(broken.pattern->stitches.size(), 8u);
  EXPECT_EQ(counted, 1);
  // There the other second opinions come last: the pipeline after them that
  // sews is kept before the second opinion that agreed and sews too.
  Packet order = skirt_packet();
  checked("broken: true", "tee_broken.yaml, good.yaml, tee.yaml", dir, "disagreement", 2).run(order);
  EXPECT_EQ(fs::path(order.metadata.at("fallback")).filename(), "tee.yaml");
  EXPECT_EQ(order.metadata.at("note.fallback"), "fallback: the first pattern could not be sewn; tee.yaml's sews");

  // Where the first pattern cannot be sewn either, a later second opinion
  // that reads other classes and sews is kept before any fallback.
  Packet first_broken = skirt_packet();
  counted = 0;
  checked("broken: true", "tee_broken.yaml, tee.yaml, counted.yaml", dir, "disagreement", 2).run(first_broken);
  EXPECT_EQ(fs::path(first_broken.metadata.at("fallback")).filename(), "tee.yaml");
  EXPECT_NE(first_broken.metadata.at("note.fallback").find(", the first pattern cannot be sewn, and its pattern sews"),
            std::string::npos)
      << first_broken.metadata.at("note.fallback");
  EXPECT_EQ(counted, 0);

  // Nothing sews: each alternative is asked once, the one after the second opinions first.
  Packet nothing = skirt_packet();
  counted = 0;
  checked("broken: true", "tee_broken.yaml, broken.yaml, tee_broken.yaml", dir, "disagreement", 2).run(nothing);
  EXPECT_EQ(nothing.metadata.at("fallback"),
            "none sews: tee_broken.yaml reads other panel classes, but its pattern cannot be sewn; broken.yaml reads "
            "the same panel classes; tee_broken.yaml cannot be sewn either; broken.yaml cannot be sewn either");
  EXPECT_EQ(nothing.metrics.at("refit.sewn"), 0);

  // More second opinions than pipelines, or without choose: disagreement, is an error.
  for (const auto& [choose, n] : {std::pair<std::string, int>{"disagreement", 3}, {"first_sewn", 2}}) {
    try {
      checked("broken: false", "tee.yaml, good.yaml", dir, choose, n);
      ADD_FAILURE() << "second_opinions " << n << " with choose " << choose << " was accepted";
    } catch (const std::exception& e) {
      const std::string want = choose == "first_sewn"
                                   ? "second_opinions is for choose: disagreement (choose is first_sewn)"
                                   : "second_opinions is 3 but 'pipelines' lists 2";
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  }
}

// Light enough for the sanitized build (three drapes), where the test above
// is left out: a later second opinion is kept, its note says what the ones
// before it did, and one that read the cloud with noise is kept with the
// input's cloud, not its own.
TEST(Fallback, ALaterSecondOpinionIsKeptWithTheInputsCloud) {
  const fs::path dir = fallback_configs();
  Packet noisy = skirt_packet();
  noisy.cloud = std::make_shared<Cloud>();
  for (Eigen::Index v = 0; v < noisy.mesh->vertices.rows(); ++v)
    noisy.cloud->push_back(
        pcl::PointXYZ(noisy.mesh->vertices(v, 0), noisy.mesh->vertices(v, 1), noisy.mesh->vertices(v, 2)));
  const std::shared_ptr<Cloud> input_cloud = noisy.cloud;
  checked("broken: false", "tee_broken.yaml, tee_noisy.yaml", dir, "disagreement", 2).run(noisy);
  EXPECT_EQ(fs::path(noisy.metadata.at("fallback")).filename(), "tee_noisy.yaml");
  const std::string& note = noisy.metadata.at("note.fallback");
  const std::string ending =
      ", and its pattern sews (before it: tee_broken.yaml reads other panel classes, but its pattern cannot be sewn)";
  ASSERT_GT(note.size(), ending.size()) << note;
  EXPECT_EQ(note.substr(note.size() - ending.size()), ending) << note;
  EXPECT_EQ(noisy.cloud, input_cloud);
  EXPECT_EQ(noisy.cloud->front().x, noisy.mesh->vertices(0, 0));
}

TEST(Fallback, SaysWhatIsMissing) {
  const fs::path dir = fallback_configs();
  // A fallback pipeline must end with the fit check that decides.
  try {
    checked_skirt(true, "no_check.yaml", dir);
    ADD_FAILURE() << "a fallback pipeline without post.refit was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no_check.yaml: a fallback pipeline must end with post.refit"),
              std::string::npos)
        << e.what();
  }
  // A fallback pipeline that falls back on itself would load forever.
  test::write_text(dir / "loop.yaml",
                   "pipeline:\n  - stage: test.predict_skirt\n  - stage: post.refit\n    with: {cache: " + cache() +
                       "}\n  - stage: post.fallback\n    with: {pipelines: [loop.yaml]}\n  - stage: post.refit\n");
  try {
    checked_skirt(true, "good.yaml, loop.yaml", dir);
    ADD_FAILURE() << "a fallback pipeline that leads back to itself was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("loop.yaml: a fallback pipeline leads back to itself"), std::string::npos)
        << e.what();
  }
  // And post.fallback needs post.refit before it.
  const Pipeline unchecked = test::pipeline_of(
      "pipeline:\n  - stage: test.predict_skirt\n  - stage: post.fallback\n    with: {pipelines: [good.yaml]}\n",
      dir.string(), Data::Mesh);
  Packet p = skirt_packet();
  EXPECT_NE(test::run_error(unchecked, p).find("put post.refit before post.fallback"), std::string::npos);
}

}  // namespace
}  // namespace nt
