// SPDX-License-Identifier: BSD-3-Clause
#include "nn/model_file.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>


namespace nt::nn {
namespace {

TEST(ModelFile, NeuralTailorReloadsToIdenticalOutputs) {
  torch::manual_seed(11);
  test::ScratchDir dir;
  NeuralTailor model(test::small_neuraltailor());
  ShapeModelInfo info;
  info.stats.point_mean = {1.5, -2, 0.25};
  info.stats.edge_std = {12.5, 9, 0.3, 0.1};
  info.training_json = R"({"epochs": 3})";
  info.stats.rotation_reference = std::vector<std::array<double, 4>>(23, {0, 0, 0, 1});
  info.stats.rotation_reference[2] = {0, 1, 0, 0};
  info.presence_groups.groups = {{0, 2}, {3, 4, 5, 6}};
  save_model(dir.path() / "m", model, info);
  EXPECT_EQ(model_architecture(dir.path() / "m"), "neuraltailor");

  LoadedNeuralTailor loaded = load_neuraltailor(dir.path() / "m");
  EXPECT_TRUE(loaded.info.stats == info.stats);
  EXPECT_EQ(loaded.info.presence_groups.groups, info.presence_groups.groups);
  EXPECT_EQ(loaded.info.classes, PanelClasses::defaults());
  EXPECT_EQ(loaded.info.training_json, R"({"epochs":3})");
  EXPECT_EQ(loaded.model->options().decoder.code, 24);
  model->eval();
  loaded.model->eval();
  const torch::Tensor x = torch::randn({2, 50, 3});
  const ShapePrediction a = model->forward(x), b = loaded.model->forward(x);
  EXPECT_TRUE(torch::equal(a.edges, b.edges));
  EXPECT_TRUE(torch::equal(a.placement, b.placement));
  EXPECT_TRUE(torch::equal(a.rows, b.rows));
  EXPECT_TRUE(torch::equal(a.presence, b.presence));
  EXPECT_EQ(a.rows.sizes(), (std::vector<int64_t>{2, 23, 14}));
  EXPECT_EQ(a.presence.sizes(), (std::vector<int64_t>{2, 23}));
  EXPECT_TRUE(torch::equal(a.attention, b.attention));
  EXPECT_THROW(load_lstm_baseline(dir.path() / "m"), std::runtime_error);
}

TEST(ModelFile, BaselineAndStitchModelsReload) {
  torch::manual_seed(12);
  test::ScratchDir dir;
  LstmBaselineOptions o;
  o.encoder = test::small_encoder(false);
  o.decoder.code = 16;
  o.decoder.hidden = 16;
  o.stitch_tags = true;
  LstmBaseline baseline(o);
  save_model(dir.path() / "b", baseline, {});
  LoadedLstmBaseline b = load_lstm_baseline(dir.path() / "b");
  EXPECT_TRUE(b.model->options().stitch_tags);
  const torch::Tensor x = torch::randn({1, 30, 3});
  EXPECT_TRUE(torch::equal(baseline->forward(x).edges, b.model->forward(x).edges));

  StitchMlp stitch;
  StitchModelInfo info;
  info.feature_min[3] = -40;
  info.threshold = 0.35;
  info.seams = {{"top_back", 3, 6, "top_front", 1, 6}, {"sleeve_lf", 0, 4, "top_front", 5, 6}};
  info.garment_seams[{"top_back", "top_front"}] = {{"top_back", 3, 6, "top_front", 1, 6}};
  save_model(dir.path() / "s", stitch, info);
  LoadedStitchMlp s = load_stitch_mlp(dir.path() / "s");
  EXPECT_EQ(s.info.garment_seams, info.garment_seams);
  EXPECT_EQ(s.info.feature_min, info.feature_min);
  EXPECT_EQ(s.info.threshold, 0.35);
  ASSERT_EQ(s.info.seams.size(), 2u);
  EXPECT_EQ(s.info.seams.begin()->class_a, "sleeve_lf");
  EXPECT_EQ(s.info.seams.rbegin()->edges_b, 6);
  // A malformed entry is refused naming the file and the entry.
  test::edit_description(dir.path() / "s", "\"top_back\",", "\"top_back\", \"x\",");
  try {
    load_stitch_mlp(dir.path() / "s");
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("model.json: seams[1]: expected [class, edge, edges, class, edge, edges]"),
              std::string::npos)
        << e.what();
  }
  save_model(dir.path() / "s2", stitch, info);
  test::edit_description(dir.path() / "s2", "\"classes\": [", "\"classes\": [7, ");
  try {
    load_stitch_mlp(dir.path() / "s2");
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("model.json: garment_seams[0]: expected {\"classes\": [names]"),
              std::string::npos)
        << e.what();
  }
  const torch::Tensor pairs = torch::randn({5, 16});
  EXPECT_TRUE(torch::equal(stitch->forward(pairs), s.model->forward(pairs)));

  // With the edges' lengths and distance among its inputs: 20 of them.
  StitchMlpOptions geometry;
  geometry.in = kGeometryInputs;
  StitchMlp wide(geometry);
  StitchModelInfo wide_info;
  wide_info.feature_min.assign(kGeometryInputs, 0.0);
  wide_info.feature_range.assign(kGeometryInputs, 2.0);
  save_model(dir.path() / "w", wide, wide_info);
  LoadedStitchMlp w = load_stitch_mlp(dir.path() / "w");
  EXPECT_EQ(w.model->options().in, kGeometryInputs);
  EXPECT_EQ(w.info.feature_range, wide_info.feature_range);
  const torch::Tensor wide_pairs = torch::randn({5, kGeometryInputs});
  EXPECT_TRUE(torch::equal(wide->forward(wide_pairs), w.model->forward(wide_pairs)));
  test::edit_description(dir.path() / "w", "\"in\": 20", "\"in\": 18");
  try {
    load_stitch_mlp(dir.path() / "w");
    ADD_FAILURE() << "accepted 18 inputs";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sizes.in: must be 16 (the edges) or 20"), std::string::npos)
        << e.what();
  }
}

TEST(ModelFile, MismatchedSizesAreReported) {
  test::ScratchDir dir;
  NeuralTailor model(test::small_neuraltailor());
  save_model(dir.path() / "m", model, {});
  // Edit the description: the weights no longer fit.
  test::edit_description(dir.path() / "m", "\"features\": 12", "\"features\": 13");
  EXPECT_THROW(load_neuraltailor(dir.path() / "m"), std::runtime_error);
  EXPECT_THROW(load_neuraltailor(dir.path() / "missing"), std::exception);
}

// Sizes come from a file anyone can edit: each is checked to be a whole number
// in range before it sizes a network (a width of 10^9 would take all memory;
// 12.5 would be cut to 12 silently), and the statistics to be finite.
TEST(ModelFile, SizesAndStatisticsOutOfRangeAreRefusedNamingTheKey) {
  test::ScratchDir dir;
  NeuralTailor model(test::small_neuraltailor());
  ShapeModelInfo info;
  info.presence_groups.groups = {{0, 2}};
  save_model(dir.path() / "m", model, info);
  auto refusal = [&](const std::string& from, const std::string& to) {
    test::ScratchDir copy;
    std::filesystem::copy(dir.path() / "m", copy.path() / "m");
    test::edit_description(copy.path() / "m", from, to);
    try {
      load_neuraltailor(copy.path() / "m");
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      const std::string file = (copy.path() / "m" / "model.json").string() + ":";
      return what.rfind(file, 0) == 0 ? what.substr(file.size()) : what;
    }
    return std::string("loaded");
  };
  EXPECT_EQ(refusal("\"k\": 5", "\"k\": 1000000"),
            ".sizes.encoder.k: expected a whole number from 1 to 128, got 1000000");
  EXPECT_EQ(refusal("\"features\": 12", "\"features\": 12.5"),
            ".sizes.encoder.features: expected a whole number from 1 to 2048, got 12.5");
  EXPECT_EQ(refusal("\"layers\": 2", "\"layers\": -3"),
            ".sizes.decoder.layers: expected a whole number from 1 to 16, got -3");
  EXPECT_EQ(refusal("\"placement\": 7", "\"placement\": 6"),
            ".sizes.decoder.placement: expected a whole number from 7 to 7, got 6");
  EXPECT_EQ(refusal("\"panel_classes\": 23", "\"panel_classes\": 18446744073709551615"),
            ".sizes.panel_classes: expected a whole number from 1 to 256, got 18446744073709551615");
  EXPECT_EQ(refusal("[\n    [\n      0,\n      2", "[\n    [\n      0,\n      23"),
            ".presence_groups[0][1]: expected a whole number from 0 to 22, got 23");
  EXPECT_NE(refusal("\"point_std\": [\n      1.0", "\"point_std\": [\n      0.0")
                .find("point_std[0]: expected a positive number, got 0.0"),
            std::string::npos);
  // The file as saved loads.
  EXPECT_EQ(refusal("\"k\": 5", "\"k\": 5"), "loaded");
}

TEST(ModelFile, AModelOfTheEarlierRepresentationIsRefusedWithAClearError) {
  test::ScratchDir dir;
  NeuralTailor model(test::small_neuraltailor());
  save_model(dir.path() / "m", model, {});
  const std::filesystem::path file = dir.path() / "m" / "model.json";
  test::edit_description(dir.path() / "m", "\"representation\": 2,", "");
  try {
    load_neuraltailor(dir.path() / "m");
    ADD_FAILURE() << "an old model was loaded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("train it again"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace nt::nn
