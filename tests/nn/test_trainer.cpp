// SPDX-License-Identifier: BSD-3-Clause
// The training machinery: schedule, balanced batches, stitch labels and
// inference rules, and a tiny shape training that checkpoints and resumes.
#include "nn_test_support.hpp"

#include "garment/geometry.hpp"
#include "garment/mesh_io.hpp"
#include "garment/placement.hpp"
#include "garment/specification.hpp"
#include "nn/model_file.hpp"
#include "nn/one_cycle.hpp"
#include "nn/stitch_model.hpp"
#include "nn/train_shape.hpp"
#include "nn/train_stitch.hpp"
#include "nn/training_data.hpp"

#include <fstream>
#include <map>
#include <set>

namespace fs = std::filesystem;

namespace nt::nn {
namespace {

TEST(OneCycle, RisesToTheMaximumThenFallsToTheEnd) {
  const OneCycle s{0.002, 0.3, 25, 1e4, 1000};
  EXPECT_DOUBLE_EQ(s.at(0), 0.002 / 25);
  EXPECT_NEAR(s.at(300), 0.002, 1e-12);
  EXPECT_NEAR(s.at(1000), 0.002 / 1e4, 1e-12);
  EXPECT_NEAR(s.at(150), (0.002 / 25 + 0.002) / 2, 1e-9);  // half way up the cosine
  for (long i = 1; i <= 300; ++i) EXPECT_GT(s.at(i), s.at(i - 1));
  for (long i = 301; i <= 1000; ++i) EXPECT_LT(s.at(i), s.at(i - 1));
}

TEST(BalancedBatches, EveryBatchHoldsTheTypesInProportion) {
  std::vector<TrainingSample> samples;
  for (auto [type, n] : {std::pair<std::string, int>{"tee", 60}, {"skirt", 30}, {"pants", 30}})
    for (int i = 0; i < n; ++i) samples.push_back(TrainingSample{type + std::to_string(i), type, {}, {}, {}});
  std::mt19937_64 rng(3);
  const auto batches = balanced_batches(samples, 12, rng);
  ASSERT_EQ(batches.size(), 10u);
  std::vector<int> seen(samples.size(), 0);
  for (const auto& b : batches) {
    std::map<std::string, int> count;
    for (int i : b) {
      ++count[samples[size_t(i)].type];
      ++seen[size_t(i)];
    }
    EXPECT_NEAR(count["tee"], 6, 2);
    EXPECT_NEAR(count["skirt"], 3, 2);
    EXPECT_NEAR(count["pants"], 3, 2);
  }
  for (int s : seen) EXPECT_EQ(s, 1);  // each sample once per epoch
}

// A stitch MLP that gives every pair the same logit (all weights 0, biases `bias`).
StitchMlp constant_stitch_model(double bias) {
  StitchMlp model{StitchMlpOptions{}};
  torch::NoGradGuard g;
  for (auto& param : model->named_parameters())
    param.value().fill_(param.key().find("bias") != std::string::npos ? bias : 0.0);
  return model;
}

Pattern with_classes(Pattern p) {
  for (auto& panel : p.panels) panel.panel_class = panel.name;
  return p;
}

// A pattern of these panels and stitches, each panel's class its name.
Pattern garment(std::vector<Panel> panels, std::vector<Stitch> stitches) {
  Pattern g;
  g.panels = std::move(panels);
  g.stitches = std::move(stitches);
  return with_classes(g);
}

const Panel kTop = test::rectangle("top_front", 40, 30, {-20, 100, 0});
const Panel kSleeve = test::rectangle("sleeve_lf", 20, 10, {20, 120, 0});

// A top of 4 edges with a sleeve sewn to its edge `edge` by the sleeve's edge 0.
Pattern tee_sewn_at(int edge) { return garment({kTop, kSleeve}, {{{"top_front", edge}, {"sleeve_lf", 0}}}); }

TEST(StitchLabels, CarriedOverByClassAndEdgeIndex) {
  const Pattern truth = with_classes(test::three_panel_pattern());
  Pattern predicted = truth;
  predicted.stitches.clear();
  predicted.panels[2].edges.resize(2);  // the predicted sleeve lacks edge 2
  const StitchExample ex = label_prediction(truth, predicted, "tee");
  ASSERT_EQ(ex.stitched.size(), 1u);
  EXPECT_EQ(ex.stitched.begin()->first, (std::pair<std::string, int>{"top_back", 3}));
  EXPECT_EQ(ex.stitched.begin()->second, (std::pair<std::string, int>{"top_front", 1}));
}

TEST(StitchInference, EachEdgeJoinsAtMostOneStitch) {
  const Pattern p = with_classes(test::three_panel_pattern());
  // Every pair equally likely to be stitched (p = sigmoid(3)): only the rules decide.
  StitchMlp model = constant_stitch_model(3.0);
  std::vector<ScoredPair> scores;
  const auto stitches = predict_stitches(model, StitchModelInfo{}, p, 0.5, &scores);
  EXPECT_EQ(scores.size(), size_t(5 * 4 + 5 * 3 + 4 * 3));  // every cross-panel pair
  std::map<std::pair<std::string, int>, int> uses;
  for (const auto& s : stitches) {
    ++uses[{s.a.panel, s.a.edge}];
    ++uses[{s.b.panel, s.b.edge}];
    EXPECT_NE(s.a.panel, s.b.panel);
  }
  for (const auto& [edge, n] : uses) EXPECT_EQ(n, 1) << edge.first << " " << edge.second;
  // In pair order the back's 4 edges go with the front's first 4 and the
  // front's last with the sleeve, leaving 2 sleeve edges free; then one
  // back-front stitch gives way to two, back-sleeve and front-sleeve: all 12
  // edges in 6 stitches.
  EXPECT_EQ(stitches.size(), 6u);
  EXPECT_EQ(uses.size(), 12u);
  // The first stitch is the most probable pair.
  const auto best = std::max_element(scores.begin(), scores.end(), [](const ScoredPair& a, const ScoredPair& b) {
    return a.probability < b.probability;
  });
  EXPECT_EQ(stitches.front().a.panel, best->pair.a.panel);
  EXPECT_EQ(stitches.front().a.edge, best->pair.a.edge);
  // Flipping an edge: endpoints swap, (cx, cy) -> (1 - cx, -cy).
  const EdgeFeature f = edge_feature(p.panels[0], 0), g = flipped(f);
  EXPECT_TRUE(g.segment<3>(0).isApprox(f.segment<3>(3)));
  EXPECT_DOUBLE_EQ(g[6], 1 - f[6]);
  EXPECT_DOUBLE_EQ(g[7], -f[7]);
}

TEST(StitchInference, GeometryInputsAreTheEdgesLengthsAndHowFarApartTheyLie) {
  // Two edges 10 cm long, 1 cm apart, walked opposite ways: 2 cm apart as
  // sewn (end to start), 20.1 cm if read the same way round.
  EdgeFeature a, b;
  a << 0, 0, 0, 10, 0, 0, 0.5, 0;
  b << 10, 0, 1, 0, 0, 1, 0.5, 0;
  EXPECT_DOUBLE_EQ(edge_distance(a, b), 2.0);
  EXPECT_DOUBLE_EQ(edge_distance(flipped(a), b), edge_distance(a, b));
  EXPECT_DOUBLE_EQ(edge_distance(b, a), 2.0);
  double raw[kGeometryInputs];
  raw_pair_inputs(a, 10, b, 12.5, kGeometryInputs, raw);
  EXPECT_DOUBLE_EQ(raw[3], 10);   // a's end
  EXPECT_DOUBLE_EQ(raw[10], 1);   // b's start, z
  EXPECT_DOUBLE_EQ(raw[16], 10);  // the lengths
  EXPECT_DOUBLE_EQ(raw[17], 12.5);
  EXPECT_DOUBLE_EQ(raw[18], 0.2);  // 2.5 of the longer's 12.5
  EXPECT_DOUBLE_EQ(raw[19], 2.0);
  EXPECT_THROW(raw_pair_inputs(a, 10, b, 12.5, 17, raw), std::invalid_argument);

  // On a pattern, normalised by the model's statistics (as many as its inputs).
  const Pattern p = with_classes(test::three_panel_pattern());
  const std::vector<EdgePair> pairs = cross_panel_pairs(p);
  StitchModelInfo info;
  info.feature_min.assign(kGeometryInputs, 0.0);
  info.feature_range.assign(kGeometryInputs, 1.0);
  info.feature_range[16] = 50;
  const torch::Tensor x = pair_features(p, pairs, info);
  ASSERT_EQ(x.size(1), kGeometryInputs);
  const Panel &pa = *p.find(pairs[3].a.panel), &pb = *p.find(pairs[3].b.panel);
  const double la = edge_length(pa, pairs[3].a.edge), lb = edge_length(pb, pairs[3].b.edge);
  EXPECT_NEAR(x[3][16].item<double>(), la / 50, 1e-6);
  EXPECT_NEAR(x[3][17].item<double>(), lb, 1e-5);
  EXPECT_NEAR(x[3][18].item<double>(), std::abs(la - lb) / std::max(la, lb), 1e-6);
  EXPECT_NEAR(x[3][19].item<double>(),
              edge_distance(edge_feature(pa, pairs[3].a.edge), edge_feature(pb, pairs[3].b.edge)), 1e-4);
  // The edges' own inputs are those of a 16-input model.
  StitchModelInfo edges_only;
  const torch::Tensor y = pair_features(p, pairs, edges_only);
  ASSERT_EQ(y.size(1), kEdgeInputs);
  EXPECT_TRUE(torch::equal(x.narrow(1, 0, kEdgeInputs), y));
}

TEST(StitchTraining, TwentyInputsTakeTheirRangesFromTheTrainingPatterns) {
  // Predictions equal to the truth: the labels are its stitches.
  const Pattern p = with_classes(test::three_panel_pattern());
  std::vector<StitchExample> examples(4, label_prediction(p, p, "hand_made"));
  ASSERT_EQ(examples[0].stitched.size(), p.stitches.size());
  StitchTrainingOptions o;
  o.epochs = 2;
  o.patience = 2;
  o.progress = false;
  o.inputs = kGeometryInputs;
  test::ScratchDir dir;
  train_stitch_model(o, examples, examples, dir.path());
  const LoadedStitchMlp m = load_stitch_mlp(dir.path() / "model");
  ASSERT_EQ(m.model->options().in, kGeometryInputs);
  double shortest = 1e9, longest = 0, farthest = 0;
  for (const Panel& panel : p.panels)
    for (size_t e = 0; e < panel.edges.size(); ++e)
      shortest = std::min(shortest, edge_length(panel, int(e))),
      longest = std::max(longest, edge_length(panel, int(e)));
  for (const EdgePair& pair : cross_panel_pairs(p))
    farthest = std::max(farthest, edge_distance(edge_feature(*p.find(pair.a.panel), pair.a.edge),
                                                edge_feature(*p.find(pair.b.panel), pair.b.edge)));
  ASSERT_GT(longest, shortest);
  EXPECT_NEAR(m.info.feature_min[16], shortest, 1e-9);
  EXPECT_NEAR(m.info.feature_range[17], longest - shortest, 1e-9);
  EXPECT_EQ(m.info.feature_min[18], 0);
  EXPECT_EQ(m.info.feature_range[18], 1);
  EXPECT_NEAR(m.info.feature_range[19], farthest, 1e-9);
  // The inference reads the saved model as it was trained: its own features.
  EXPECT_EQ(pair_features(p, cross_panel_pairs(p), m.info).size(1), kGeometryInputs);
}

TEST(StitchInference, AStitchThatCutsAPanelOutGivesWayToTwo) {
  // back 3 - front 1 is the surest pair, but back 3 - sleeve 0 and
  // front 1 - sleeve 2 are sure too, and nothing else wants those sleeve
  // edges: taken most probable first, the sleeve would be cut out.
  const Pattern p = with_classes(test::three_panel_pattern());
  std::vector<ScoredPair> scored;
  for (const EdgePair& pair : cross_panel_pairs(p)) {
    auto is = [&](const char* a, int ea, const char* b, int eb) {
      return (pair.a.panel == a && pair.a.edge == ea && pair.b.panel == b && pair.b.edge == eb) ||
             (pair.a.panel == b && pair.a.edge == eb && pair.b.panel == a && pair.b.edge == ea);
    };
    double prob = 0.01;
    if (is("top_back", 3, "top_front", 1)) prob = 0.95;
    if (is("top_back", 3, "sleeve_lf", 0)) prob = 0.8;
    if (is("top_front", 1, "sleeve_lf", 2)) prob = 0.7;
    scored.push_back({pair, prob});
  }
  ASSERT_EQ(p.panels[2].name, "sleeve_lf");
  const auto stitches = select_stitches(p, StitchModelInfo{}, scored, 0.5);
  std::set<std::pair<std::pair<std::string, int>, std::pair<std::string, int>>> got;
  for (const auto& s : stitches)
    got.insert(std::minmax(std::make_pair(s.a.panel, s.a.edge), std::make_pair(s.b.panel, s.b.edge)));
  const decltype(got) expected = {
      std::minmax(std::make_pair(std::string("top_back"), 3), std::make_pair(std::string("sleeve_lf"), 0)),
      std::minmax(std::make_pair(std::string("top_front"), 1), std::make_pair(std::string("sleeve_lf"), 2))};
  EXPECT_EQ(got, expected);
  // When one of the two is not sure, the surest pair stays.
  for (auto& s : scored)
    if (s.probability == 0.7) s.probability = 0.3;
  const auto kept = select_stitches(p, StitchModelInfo{}, scored, 0.5);
  ASSERT_EQ(kept.size(), 2u);  // and the sleeve joined to the rest by a pair of free edges
  EXPECT_EQ(std::minmax(kept[0].a.panel, kept[0].b.panel),
            std::minmax(std::string("top_back"), std::string("top_front")));
  EXPECT_TRUE(kept[1].a.panel == "sleeve_lf" || kept[1].b.panel == "sleeve_lf");
}

TEST(StitchInference, OnlyKindsOfSeamTheTrainingGarmentsHaveAreStitched) {
  const Pattern p = with_classes(test::three_panel_pattern());
  StitchMlp model = constant_stitch_model(3.0);
  // The truth's own seams: their kinds, smaller side first.
  const std::set<SeamKind> kinds = seam_kinds({p});
  ASSERT_EQ(kinds.size(), p.stitches.size());
  const SeamKind k = seam_kind(p, p.stitches[0].a, p.stitches[0].b);
  EXPECT_EQ(seam_kind(p, p.stitches[0].b, p.stitches[0].a).class_a, k.class_a);  // either order, one kind
  EXPECT_FALSE(k.class_b < k.class_a);
  StitchModelInfo info;
  info.seams = kinds;
  // Every pair is equally likely: without the kinds, 5 stitches of any edges
  // (the test above); with them, exactly the truth's.
  const auto stitches = predict_stitches(model, info, p, 0.5);
  std::set<SeamKind> got;
  for (const auto& s : stitches) got.insert(seam_kind(p, s.a, s.b));
  EXPECT_EQ(stitches.size(), p.stitches.size());
  EXPECT_EQ(got, kinds);
  // Panels of classes the kinds sew together, in shapes they never show
  // together (here: every kind names other edge counts), are left to the
  // model; classes they never sew together (the sleeve and the back) are not
  // sewn: the front's 5 edges each get a partner, none is sleeve to back.
  StitchModelInfo other;
  for (SeamKind k : kinds) {
    k.edges_a += 1, k.edges_b += 1;
    other.seams.insert(k);
  }
  const auto free = predict_stitches(model, other, p, 0.5);
  EXPECT_EQ(free.size(), 5u);
  for (const auto& s : free)
    EXPECT_TRUE(s.a.panel == "top_front" || s.b.panel == "top_front") << s.a.panel << " " << s.b.panel;
}

TEST(StitchInference, APatternWithTheClassesOfTrainingGarmentsIsSewnAsThoseAre) {
  const Pattern p = with_classes(test::three_panel_pattern());
  StitchMlp model = constant_stitch_model(3.0);
  // The kinds of all garments leave every pair to the model (other edge
  // counts, as in the test above); the garments with this pattern's classes
  // have exactly the truth's seams.
  const std::set<SeamKind> kinds = seam_kinds({p});
  StitchModelInfo info;
  for (SeamKind k : kinds) {
    k.edges_a += 1, k.edges_b += 1;
    info.seams.insert(k);
  }
  const std::vector<std::string> classes = class_set(p);
  EXPECT_EQ(classes, (std::vector<std::string>{"sleeve_lf", "top_back", "top_front"}));
  info.garment_seams = garment_seam_kinds({p});
  ASSERT_EQ(info.garment_seams.size(), 1u);
  EXPECT_EQ(info.garment_seams.at(classes), kinds);
  std::set<SeamKind> got;
  for (const auto& s : predict_stitches(model, info, p, 0.5)) got.insert(seam_kind(p, s.a, s.b));
  EXPECT_EQ(got, kinds);
  // Garments of another class set, with a class this pattern lacks, do not
  // decide for it.
  info.garment_seams = {{{"collar", "sleeve_lf", "top_front"}, kinds}};
  const auto free = predict_stitches(model, info, p, 0.5);
  EXPECT_EQ(free.size(), 5u);
  EXPECT_NE(free.size(), kinds.size());
}

TEST(StitchInference, ClassesThatGarmentsOfThePatternsClassesSewAreSewnAsThoseDo) {
  StitchMlp model = constant_stitch_model(3.0);  // every pair equally likely: the kinds decide
  // Training garments: a tee (its sleeve at the front's edge 1), a jacket
  // (the same shapes, the sleeve at edge 0, with a left front) and a front
  // with a collar at its edge 2 beside a left front.
  const Panel &front = kTop, &sleeve = kSleeve;
  const Panel left = test::rectangle("top_front_left", 20, 30, {20, 100, 0});
  const Panel collar = test::rectangle("collar", 20, 5, {-10, 130, 0});
  const Pattern tee = tee_sewn_at(1);
  const Pattern jacket =
      garment({front, sleeve, left}, {{{"top_front", 0}, {"sleeve_lf", 0}}, {{"top_front", 3}, {"top_front_left", 1}}});
  const Pattern collared =
      garment({front, left, collar}, {{{"top_front", 2}, {"collar", 0}}, {{"top_front", 3}, {"top_front_left", 1}}});
  StitchModelInfo info;
  info.seams = seam_kinds({tee, jacket, collared});
  info.garment_seams = garment_seam_kinds({tee, jacket, collared});
  ASSERT_EQ(info.seams.size(), 4u);

  // A front with a sleeve and a collar, classes no training garment has: the
  // sleeve goes where the tee, made of its classes, has it, not first in
  // order where the jacket has it; the collar, which no garment of these
  // classes sews, by all the kinds.
  const Pattern p = garment({front, sleeve, collar}, {});
  const StitchModelInfo parts = seams_of_parts(info, p);
  std::set<SeamKind> expected = seam_kinds({tee, collared});
  EXPECT_EQ(parts.seams, expected);
  const std::set<SeamKind> sewn = {seam_kind(tee, tee.stitches[0].a, tee.stitches[0].b),
                                   seam_kind(collared, collared.stitches[0].a, collared.stitches[0].b)};
  for (const bool splitting : {false, true}) {
    Pattern q = p;
    const auto stitches =
        splitting ? predict_stitches_splitting(model, info, q, 0.5) : predict_stitches(model, info, q, 0.5);
    std::set<SeamKind> got;
    for (const auto& s : stitches) got.insert(seam_kind(q, s.a, s.b));
    EXPECT_EQ(got, sewn) << (splitting ? "splitting" : "plain");
    EXPECT_EQ(stitches.size(), 2u);
  }
  // The jacket's own classes are sewn as the jacket is; the kinds are the model's.
  const Pattern j = garment({front, sleeve, left}, {});
  EXPECT_EQ(seams_of_parts(info, j).seams, info.seams);
  std::set<SeamKind> got;
  for (const auto& s : predict_stitches(model, info, j, 0.5)) got.insert(seam_kind(j, s.a, s.b));
  EXPECT_EQ(got, seam_kinds({jacket}));
}

// A top over two trouser halves: the top's bottom in two halves (edges 0 and
// 1), each sewn to the top edge (2) of one half; `split` false gives the top
// with its bottom in one edge, as a model reading a tee's top would.
Pattern top_over_trousers(bool split) {
  Pattern p;
  Panel top = test::rectangle("top_front", 40, 30, {-20, 100, 0});
  if (split) split_edge(top, 0);
  p.panels.push_back(top);
  p.panels.push_back(test::rectangle("pant_front_right", 20, 60, {-20, 40, 0}));
  p.panels.push_back(test::rectangle("pant_front_left", 20, 60, {0, 40, 0}));
  if (split) p.stitches = {{{"top_front", 0}, {"pant_front_right", 2}}, {{"top_front", 1}, {"pant_front_left", 2}}};
  return with_classes(p);
}

TEST(StitchInference, AnEdgeTooFewForTheSeamsOfItsClassesIsSplit) {
  StitchMlp model = constant_stitch_model(3.0);  // every pair equally likely: the kinds decide
  StitchModelInfo info;
  info.seams = seam_kinds({top_over_trousers(true)});
  ASSERT_EQ(info.seams.size(), 2u);

  Pattern p = top_over_trousers(false);
  const Eigen::Vector2d middle = 0.5 * (p.panels[0].vertices[0] + p.panels[0].vertices[1]);
  std::vector<EdgeRef> splits;
  const auto stitches = predict_stitches_splitting(model, info, p, 0.5, &splits);
  // The bottom (edge 0) is split, the only split whose two halves are both
  // sewn as the training garment sews them; the stitches are exactly its.
  ASSERT_EQ(splits.size(), 1u);
  EXPECT_EQ(splits[0], (EdgeRef{"top_front", 0}));
  ASSERT_EQ(p.panels[0].edges.size(), 5u);
  EXPECT_TRUE((p.panels[0].vertices[1] - middle).norm() < 1e-12);
  std::set<SeamKind> got;
  for (const auto& s : stitches) got.insert(seam_kind(p, s.a, s.b));
  EXPECT_EQ(got, info.seams);
  EXPECT_EQ(stitches.size(), 2u);
  EXPECT_EQ(p.stitches, stitches);  // numbered as the split pattern's edges
  // Without the split the same model sews the undivided top anyhow: its shape
  // is never sewn to trousers, so the kinds leave it to the model.
  const Pattern undivided = top_over_trousers(false);
  std::set<SeamKind> plain;
  for (const auto& s : predict_stitches(model, info, undivided, 0.5)) plain.insert(seam_kind(undivided, s.a, s.b));
  EXPECT_NE(plain, info.seams);

  // Where training garments have the pattern's classes, its shapes are theirs:
  // nothing is split. Nor is a top that already has its two halves.
  StitchModelInfo same = info;
  same.garment_seams = garment_seam_kinds({top_over_trousers(true)});
  Pattern kept = top_over_trousers(false);
  splits.clear();
  predict_stitches_splitting(model, same, kept, 0.5, &splits);
  EXPECT_TRUE(splits.empty());
  EXPECT_EQ(kept.panels, top_over_trousers(false).panels);
  Pattern halves = top_over_trousers(true);
  halves.stitches.clear();
  const Pattern before = halves;
  const auto sewn = predict_stitches_splitting(model, info, halves, 0.5, &splits);
  EXPECT_TRUE(splits.empty());
  EXPECT_EQ(halves.panels, before.panels);
  EXPECT_EQ(halves.stitches, sewn);
  EXPECT_EQ(sewn.size(), 2u);  // the two halves, as the training garment
}

TEST(StitchInference, ASplitPanelKeepsTheSeamsOfItsShapeWithOtherClasses) {
  StitchMlp model = constant_stitch_model(3.0);
  // Training garments: the top over trousers, and a top of 4 edges with a
  // sleeve sewn to its right side (edge 1) by the sleeve's edge 0.
  const Pattern tee = tee_sewn_at(1);
  StitchModelInfo info;
  info.seams = seam_kinds({top_over_trousers(true), tee});
  ASSERT_EQ(info.seams.size(), 3u);

  // A top of 4 edges with a sleeve and trousers: split at its bottom, its
  // right side is edge 2, and the sleeve is sewn there, as the tee's is.
  Pattern p = top_over_trousers(false);
  p.panels.push_back(tee.panels[1]);
  std::vector<EdgeRef> splits;
  const auto stitches = predict_stitches_splitting(model, info, p, 0.5, &splits);
  ASSERT_EQ(splits.size(), 1u);
  EXPECT_EQ(splits[0], (EdgeRef{"top_front", 0}));
  std::set<SeamKind> got;
  for (const auto& s : stitches) got.insert(seam_kind(p, s.a, s.b));
  std::set<SeamKind> expected = seam_kinds({top_over_trousers(true)});
  expected.insert(SeamKind{"sleeve_lf", 0, 4, "top_front", 2, 5});
  EXPECT_EQ(got, expected);

  // Also where another training garment sews a 5-edge top to a sleeve, by
  // its edge 3 (its extra edge lies elsewhere): the split top is sewn to
  // the sleeve as the 4-edge top is.
  Pattern other = tee;
  split_edge(other.panels[0], 2);
  other.stitches = {{{"top_front", 3}, {"sleeve_lf", 0}}};
  info.seams.insert(seam_kind(other, other.stitches[0].a, other.stitches[0].b));
  ASSERT_EQ(info.seams.size(), 4u);
  Pattern again = top_over_trousers(false);
  again.panels.push_back(tee.panels[1]);
  got.clear();
  for (const auto& s : predict_stitches_splitting(model, info, again, 0.5)) got.insert(seam_kind(again, s.a, s.b));
  EXPECT_EQ(got, expected);
}

TEST(StitchInference, APanelReadWithItsEdgeSplitIsSewnAsItsShapeBeforeTheSplit) {
  StitchMlp model = constant_stitch_model(3.0);
  // Training garments: the top over trousers (its bottom in two halves) and
  // a tee, a top of 4 edges with a sleeve at its left side (edge 2).
  const Pattern tee = tee_sewn_at(2);
  StitchModelInfo info;
  info.seams = seam_kinds({top_over_trousers(true), tee});
  info.garment_seams = garment_seam_kinds({top_over_trousers(true), tee});

  // A top read with its bottom in two halves, beside trousers and a sleeve:
  // it is the tee's top split at edge 0, so the sleeve goes at edge 3; no
  // training garment sews a 5-edge top to a sleeve, and without that the
  // first free edge in order (2) would take it.
  Pattern p = top_over_trousers(true);
  p.stitches.clear();
  p.panels.push_back(tee.panels[1]);
  const Pattern before = p;
  std::vector<EdgeRef> splits;
  const auto stitches = predict_stitches_splitting(model, info, p, 0.5, &splits);
  EXPECT_TRUE(splits.empty());  // nothing more is split
  EXPECT_EQ(p.panels, before.panels);
  std::set<SeamKind> got;
  for (const auto& s : stitches) got.insert(seam_kind(p, s.a, s.b));
  std::set<SeamKind> expected = seam_kinds({top_over_trousers(true)});
  expected.insert(SeamKind{"sleeve_lf", 0, 4, "top_front", 3, 5});
  EXPECT_EQ(got, expected);
  std::set<SeamKind> plain;
  for (const auto& s : predict_stitches(model, info, before, 0.5)) plain.insert(seam_kind(before, s.a, s.b));
  EXPECT_TRUE(plain.count(SeamKind{"sleeve_lf", 0, 4, "top_front", 2, 5}));
}

TEST(StitchInference, SeamsOnlyGarmentsWithThePartnersMakeAreNotCarriedOver) {
  StitchMlp model = constant_stitch_model(3.0);
  // Training garments: the top over trousers; a tee with a collar, its
  // sleeve at the top's edge 3; and a garment with trousers whose 4-edge top
  // (split already, as far as the rule knows) has its sleeve at edge 2.
  const Panel &top = kTop, &sleeve = kSleeve;
  const Panel collar = test::rectangle("collar", 20, 5, {-10, 130, 0});
  const Pattern trousers = top_over_trousers(false);
  const Panel& right = *trousers.find("pant_front_right");
  const Panel& left = *trousers.find("pant_front_left");
  const Pattern tee =
      garment({top, sleeve, collar}, {{{"top_front", 3}, {"sleeve_lf", 0}}, {{"top_front", 1}, {"collar", 0}}});
  const Pattern other =
      garment({top, sleeve, collar, right, left}, {{{"top_front", 2}, {"sleeve_lf", 0}},
                                                   {{"top_front", 1}, {"collar", 0}},
                                                   {{"pant_front_right", 1}, {"pant_front_left", 3}}});
  StitchModelInfo info;
  info.seams = seam_kinds({top_over_trousers(true), tee, other});
  info.garment_seams = garment_seam_kinds({top_over_trousers(true), tee, other});

  // A top of 4 edges beside trousers and a sleeve is split at its bottom;
  // its sleeve goes where the tee's goes, one edge on (4), not where the
  // garment with trousers has it (which would be 3, the first in order).
  Pattern p = garment({top, right, left, sleeve}, {});
  std::vector<EdgeRef> splits;
  std::set<SeamKind> got;
  for (const auto& s : predict_stitches_splitting(model, info, p, 0.5, &splits)) got.insert(seam_kind(p, s.a, s.b));
  ASSERT_EQ(splits.size(), 1u);
  EXPECT_EQ(splits[0], (EdgeRef{"top_front", 0}));
  EXPECT_TRUE(got.count(SeamKind{"sleeve_lf", 0, 4, "top_front", 4, 5}));
  EXPECT_FALSE(got.count(SeamKind{"sleeve_lf", 0, 4, "top_front", 3, 5}));
}

// A waistband 40 x 6 cm under the top of top_over_trousers, its bottom
// (edge 0) in two halves where `split`, as trousers' waistband has it.
Panel waistband(bool split) {
  Panel band = test::rectangle("waistband", 40, 6, {-20, 94, 0});
  if (split) split_edge(band, 0);
  return band;
}

// The training garments of the merge tests: the top over trousers (its
// bottom in two halves); a dress's top of 4 edges, its bottom (0) sewn to the
// top (2) of a 4-edge waistband; and trousers' waistband of 5 edges, its
// bottom halves sewn to the trousers. Their kinds of seam only, not their
// class sets (as a model of an older format has them): the top with the
// waistband alone, the dress's set, is not taken for a training garment's.
StitchModelInfo waistband_garments() {
  const Pattern over = top_over_trousers(true);
  const Panel &right = *over.find("pant_front_right"), &left = *over.find("pant_front_left");
  const Pattern dress = garment({kTop, waistband(false)}, {{{"top_front", 0}, {"waistband", 2}}});
  const Pattern trousers = garment({waistband(true), right, left}, {{{"waistband", 0}, {"pant_front_right", 2}},
                                                                    {{"waistband", 1}, {"pant_front_left", 2}}});
  StitchModelInfo info;
  info.seams = seam_kinds({over, dress, trousers});
  return info;
}

// The top over trousers with its bottom in halves (`bent`: their middle 10 cm
// lower, a corner of 53 degrees), beside trousers' waistband.
Pattern top_over_waistband(bool bent) {
  Panel top = *top_over_trousers(true).find("top_front");
  if (bent) top.vertices[1].y() -= 10;
  return garment({top, waistband(true)}, {});
}

TEST(StitchInference, AnEdgeTooManyForTheSeamsOfItsClassesIsMerged) {
  const StitchModelInfo info = waistband_garments();
  // A top read with its bottom in two halves, as over the trousers, beside
  // the trousers' waistband: the waistband wants the dress's top, whose
  // bottom is one edge (in whatever shape the waistband is), so the halves
  // are merged back into the top's bottom, and that is sewn to the waistband.
  StitchMlp model = constant_stitch_model(3.0);  // every pair sure and equally likely
  Pattern p = top_over_waistband(false);
  std::vector<EdgeRef> splits, merges;
  const auto stitches = predict_stitches_splitting(model, info, p, 0.5, &splits, &merges);
  ASSERT_EQ(merges.size(), 1u);
  EXPECT_EQ(merges[0], (EdgeRef{"top_front", 0}));
  EXPECT_TRUE(splits.empty());
  const Panel& top = *p.find("top_front");
  ASSERT_EQ(top.edges.size(), 4u);
  EXPECT_FALSE(top.edges[0].curved);
  for (int v = 0; v < 4; ++v) EXPECT_TRUE((top.vertices[size_t(v)] - kTop.vertices[size_t(v)]).norm() < 1e-12) << v;
  bool bottom_to_band = false;
  for (const Stitch& st : stitches)
    bottom_to_band |= (st.a == EdgeRef{"top_front", 0} && st.b.panel == "waistband") ||
                      (st.b == EdgeRef{"top_front", 0} && st.a.panel == "waistband");
  EXPECT_TRUE(bottom_to_band);
  EXPECT_EQ(p.stitches, stitches);  // numbered as the merged pattern's edges

  // Not where the halves meet at a corner (two edges, not one in two), nor
  // where the model is less sure of the joined seam than not (p = 0.38,
  // above a threshold of 0.3 but below one half).
  Pattern bent = top_over_waistband(true);
  merges.clear();
  predict_stitches_splitting(model, info, bent, 0.5, &splits, &merges);
  EXPECT_TRUE(merges.empty());
  EXPECT_EQ(bent.find("top_front")->edges.size(), 5u);
  StitchMlp unsure = constant_stitch_model(-0.5);
  Pattern q = top_over_waistband(false);
  predict_stitches_splitting(unsure, info, q, 0.3, &splits, &merges);
  EXPECT_TRUE(merges.empty());
  EXPECT_EQ(q.find("top_front")->edges.size(), 5u);
}

// The kinds of seam and the class sets of these training garments.
StitchModelInfo trained_on(const std::vector<Pattern>& garments) {
  StitchModelInfo info;
  info.seams = seam_kinds(garments);
  info.garment_seams = garment_seam_kinds(garments);
  return info;
}

// Sewn by a model sure of every pair, the top of `p` (5 edges) is not merged.
void expect_top_kept(const StitchModelInfo& info, Pattern p) {
  StitchMlp model = constant_stitch_model(3.0);
  std::vector<EdgeRef> splits, merges;
  predict_stitches_splitting(model, info, p, 0.5, &splits, &merges);
  EXPECT_TRUE(merges.empty());
  EXPECT_EQ(p.find("top_front")->edges.size(), 5u);
}

TEST(StitchInference, APanelStillSewnToClassesThatWantItsHalvesIsNotMerged) {
  // Training garments: the top over trousers and the dress. A top read with
  // its bottom in halves, beside the dress's waistband and trousers read
  // with an edge more than the training garments' (so that the kinds leave
  // the top and the trousers to the model): merging the halves sews the
  // joined bottom to the waistband as the dress's, but the model then sews
  // the top's other edges to the trousers, which training garments sew only
  // to a top of 5 edges; the halves stay.
  const Pattern over = top_over_trousers(true);
  const Pattern dress = garment({kTop, waistband(false)}, {{{"top_front", 0}, {"waistband", 2}}});
  Panel right = *over.find("pant_front_right"), left = *over.find("pant_front_left");
  split_edge(right, 0);
  split_edge(left, 0);
  expect_top_kept(trained_on({over, dress}), garment({*over.find("top_front"), waistband(false), right, left}, {}));
}

TEST(StitchInference, APanelOfAShapeTrainingGarmentsSewToTheSameClassesIsNotMerged) {
  // Training garments: a tee whose sleeve is sewn to its top's bottom (edge
  // 0), and a jacket (with a left front) whose top of 5 edges, its bottom in
  // halves, has the sleeve at edge 3. A top read with its bottom in halves,
  // beside a sleeve and a collar (classes no garment has): the tee, made of
  // the pattern's classes, decides how the top and the sleeve are sewn, but
  // the jacket shows a 5-edge top beside a sleeve, so the halves stay (as a
  // hooded tee's back keeps its neck in halves, the edge count of a hooded
  // jacket's).
  Panel halves = kTop;
  split_edge(halves, 0);
  const Panel left = test::rectangle("top_front_left", 20, 30, {20, 100, 0});
  const Pattern tee = tee_sewn_at(0);
  const Pattern jacket = garment({halves, kSleeve, left}, {{{"top_front", 3}, {"sleeve_lf", 0}}});
  expect_top_kept(trained_on({tee, jacket}),
                  garment({halves, kSleeve, test::rectangle("collar", 20, 5, {-10, 130, 0})}, {}));
}

TEST(StitchInference, PanelsLeftApartAreJoinedIntoOnePiece) {
  const Pattern p = with_classes(test::three_panel_pattern());
  // Every pair equally unlikely (p = sigmoid(-3), below the threshold).
  StitchMlp model = constant_stitch_model(-3.0);
  // Without the kinds: the fewest stitches that make one piece, 3 panels by 2.
  const auto any = predict_stitches(model, StitchModelInfo{}, p, 0.5);
  ASSERT_EQ(any.size(), 2u);
  std::set<std::string> sewn;
  for (const auto& s : any) sewn.insert(s.a.panel), sewn.insert(s.b.panel);
  EXPECT_EQ(sewn.size(), 3u);
  // With the truth's kinds, the joining stitches are kinds of the truth's
  // (the sleeve only to the front, as the truth sews it).
  StitchModelInfo info;
  info.seams = seam_kinds({p});
  const auto kinds = predict_stitches(model, info, p, 0.5);
  ASSERT_EQ(kinds.size(), 2u);
  for (const auto& s : kinds) EXPECT_TRUE(info.seams.count(seam_kind(p, s.a, s.b))) << s.a.panel << " " << s.b.panel;
  // Kinds that allow no pair at all: the panels are still joined.
  StitchModelInfo none;
  none.seams.insert(SeamKind{"nothing", 0, 1, "nothing_else", 0, 1});
  EXPECT_EQ(predict_stitches(model, none, p, 0.5).size(), 2u);
}

// A dataset of 2 types x 4 samples on disk: the three-panel pattern, scaled, and a flat mesh of its panels.
fs::path tiny_dataset() {
  const fs::path root = fs::temp_directory_path() / ("nt_tiny_dataset_" + std::to_string(::getpid()));
  fs::remove_all(root);
  DatasetSplit split;
  for (const std::string type : {"tee", "jacket"})
    for (int i = 0; i < 4; ++i) {
      Pattern p = with_classes(test::three_panel_pattern());
      if (type == "jacket") p.panels.pop_back(), p.stitches.pop_back();
      for (auto& panel : p.panels)
        for (auto& v : panel.vertices) v *= 1.0 + 0.05 * i;
      const std::string name = type + "_" + std::to_string(i);
      const fs::path folder = root / (type + "_4") / name;
      fs::create_directories(folder);
      write_specification(p, folder / "specification.json");
      TriangleMesh mesh;  // a fan of each panel's vertices, placed in 3D
      std::vector<Eigen::Vector3f> v;
      std::vector<Eigen::Vector3i> f;
      for (const auto& panel : p.panels) {
        const int base = int(v.size());
        for (const auto& q : panel.vertices)
          v.push_back((panel.translation + Eigen::Vector3d(q.x(), q.y(), 0)).cast<float>());
        for (size_t k = 1; k + 1 < panel.vertices.size(); ++k) f.emplace_back(base, base + int(k), base + int(k) + 1);
      }
      mesh.vertices.resize(long(v.size()), 3);
      for (size_t k = 0; k < v.size(); ++k) mesh.vertices.row(long(k)) = v[k].transpose();
      mesh.faces.resize(long(f.size()), 3);
      for (size_t k = 0; k < f.size(); ++k) mesh.faces.row(long(k)) = f[k].transpose();
      write_obj(mesh, folder / (name + "_sim.obj"));
      (i < 3 ? split.train : split.validation).push_back(type + "_4/" + name);
    }
  write_split(split, root / "split.json");
  return root;
}

// The tiny dataset's training and validation samples, 128 points each.
std::pair<std::vector<TrainingSample>, std::vector<TrainingSample>> tiny_samples(const fs::path& root) {
  DataOptions data;
  data.root = root;
  data.points = 128;
  data.progress = false;
  const DatasetSplit split = read_dataset_split(root);
  return {load_samples(data, split.train), load_samples(data, split.validation)};
}

// A small NeuralTailor trained quickly on it.
ShapeTrainingOptions tiny_training() {
  ShapeTrainingOptions o;
  o.points = 128;
  o.neuraltailor = test::small_neuraltailor();
  o.batch = 4;
  o.max_lr = 0.01;
  o.progress = false;
  return o;
}

TEST(ShapeTraining, TrainsCheckpointsAndResumes) {
  test::use_two_threads();
  const fs::path root = tiny_dataset();
  const auto [train, validation] = tiny_samples(root);
  ASSERT_EQ(train.size(), 6u);
  ASSERT_EQ(validation.size(), 2u);
  EXPECT_EQ(train[0].points.sizes(), (std::vector<int64_t>{8 * 128, 3}));  // the dense cloud to draw from
  // Centred: the points on their area centroid, the translations relative to it.
  EXPECT_LT(train[0].points.mean(0).abs().max().item<double>(), 3.0);
  const auto u = train[0].tensors.placement;
  const int front = *PanelClasses::defaults().index_of("top_front");
  const Eigen::Vector3d truth_u = universal_translation(*train[0].truth.find("top_front"));
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(u[front][4 + j].item<double>(), truth_u[j] - train[0].centroid[j], 1e-9);

  ShapeTrainingOptions o = tiny_training();
  o.epochs = 6;
  const fs::path out = root / "model";
  o.max_hours = 1e-9;  // stops after the first epoch, as a time budget would
  ShapeTrainingResult first = train_shape_model(o, train, validation, PanelClasses::defaults(), out);
  EXPECT_TRUE(first.out_of_time);
  EXPECT_EQ(first.epochs_run, 1);
  o.max_hours = 0;
  ShapeTrainingResult rest = train_shape_model(o, train, validation, PanelClasses::defaults(), out);
  EXPECT_EQ(rest.epochs_run, 6);  // the resumed run did epochs 2 to 6
  std::ifstream log(out / "log.csv");
  int lines = 0;
  for (std::string l; std::getline(log, l);) ++lines;
  EXPECT_EQ(lines, 1 + 6);
  ShapeModelInfo info;
  ShapeModel best = ShapeModel::load(out / "model", &info);
  // The saved model is the best one: its validation loss is the best recorded.
  std::vector<PatternTensors> train_tensors;
  for (const auto& sample : train) train_tensors.push_back(sample.tensors);
  const ShapeLosses again =
      evaluate_losses(best, validation, info.stats, o.batch, rest.best_epoch, o.points, LossScale::of(train_tensors));
  EXPECT_NEAR(again.total.item<double>(), rest.best_validation, 1e-4 * rest.best_validation);
  EXPECT_LE(rest.best_validation, first.best_validation);
  EXPECT_TRUE(fs::exists(out / "loss.svg"));
  fs::remove_all(root);
}

TEST(ShapeTraining, FineTuningStartsFromTheGivenModel) {
  test::use_two_threads();
  const fs::path root = tiny_dataset();
  const auto [train, validation] = tiny_samples(root);
  ShapeTrainingOptions o = tiny_training();
  o.epochs = 3;
  train_shape_model(o, train, validation, PanelClasses::defaults(), root / "first");
  ShapeModel first = ShapeModel::load(root / "first" / "model");

  // A nearly zero learning rate: the tuned model keeps the weights it started
  // from; a new model does not have them.
  o.init = root / "first" / "model";
  o.epochs = 1;
  o.max_lr = 1e-9;
  o.seed = 2;
  train_shape_model(o, train, validation, PanelClasses::defaults(), root / "tuned");
  o.init.clear();
  train_shape_model(o, train, validation, PanelClasses::defaults(), root / "fresh");
  ShapeModel tuned = ShapeModel::load(root / "tuned" / "model");
  ShapeModel fresh = ShapeModel::load(root / "fresh" / "model");
  const auto a = first.module().parameters(), b = tuned.module().parameters(), c = fresh.module().parameters();
  ASSERT_EQ(a.size(), b.size());
  double tuned_change = 0, fresh_change = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    tuned_change = std::max(tuned_change, (a[i] - b[i]).abs().max().item<double>());
    fresh_change = std::max(fresh_change, (a[i] - c[i]).abs().max().item<double>());
  }
  EXPECT_LT(tuned_change, 1e-5);
  EXPECT_GT(fresh_change, 1e-2);

  ShapeTrainingOptions baseline = o;  // the wrong architecture is refused, naming the folder
  baseline.architecture = "lstm_baseline";
  baseline.init = root / "first" / "model";
  try {
    train_shape_model(baseline, train, validation, PanelClasses::defaults(), root / "wrong");
    ADD_FAILURE() << "an lstm_baseline training started from a neuraltailor model";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((root / "first" / "model").string()), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace nt::nn
