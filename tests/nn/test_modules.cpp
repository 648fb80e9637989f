// SPDX-License-Identifier: BSD-3-Clause
#include "nn/edge_conv.hpp"
#include "nn/models.hpp"
#include "nn/modules.hpp"
#include "nn/predict.hpp"
#include "nn/sparsemax.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

namespace nt::nn {
namespace {

TEST(SparseMax, OutputsAreADistributionWithExactZeros) {
  const torch::Tensor scores =
      torch::tensor({{3.0, 1.0, 0.2, -1.0}, {0.9, 0.4, 0.45, 0.1}, {2.0, 2.0, -5.0, 1.0}}, torch::kFloat64);
  const torch::Tensor p = sparsemax(scores);
  EXPECT_TRUE(torch::allclose(p.sum(-1), torch::ones({3}, torch::kFloat64)));
  EXPECT_TRUE((p >= 0).all().item<bool>());
  // A dominant score takes everything; softmax would give every class some weight.
  EXPECT_DOUBLE_EQ(p[0][0].item<double>(), 1.0);
  EXPECT_EQ(p[0][1].item<double>(), 0.0);
  EXPECT_EQ(p[2][2].item<double>(), 0.0);
  // Close scores share: (0.9, 0.4, 0.45, 0.1) has support 3 and tau = (1.75 - 1) / 3.
  EXPECT_NEAR(p[1][0].item<double>(), 0.65, 1e-12);
  EXPECT_NEAR(p[1][1].item<double>(), 0.15, 1e-12);
  EXPECT_EQ(p[1][3].item<double>(), 0.0);
  EXPECT_NEAR(p[2][0].item<double>(), 0.5, 1e-12);
}

TEST(SparseMax, GradientMatchesCentralDifferences) {
  torch::manual_seed(3);
  const torch::Tensor z0 = torch::randn({5, 7}, torch::kFloat64);
  const torch::Tensor weights = torch::randn({5, 7}, torch::kFloat64);
  torch::Tensor z = z0.clone().requires_grad_(true);
  (sparsemax(z) * weights).sum().backward();
  const torch::Tensor analytic = z.grad();
  const double h = 1e-6;
  auto f = [&](const torch::Tensor& x) { return (sparsemax(x) * weights).sum().item<double>(); };
  int nonzero = 0;
  for (int64_t i = 0; i < 5; ++i)
    for (int64_t j = 0; j < 7; ++j) {
      torch::Tensor up = z0.clone(), down = z0.clone();
      up[i][j] += h;
      down[i][j] -= h;
      const double numeric = (f(up) - f(down)) / (2 * h);
      EXPECT_NEAR(analytic[i][j].item<double>(), numeric, 1e-6) << i << "," << j;
      nonzero += std::abs(numeric) > 1e-9;
    }
  EXPECT_GT(nonzero, 5);
}

TEST(EdgeConv, NeighboursIncludeThePointItself) {
  torch::manual_seed(1);
  const torch::Tensor x = torch::randn({50, 3});
  const torch::Tensor idx = nearest_neighbours(x, x, 5);
  ASSERT_EQ(idx.sizes(), (std::vector<int64_t>{50, 5}));
  for (int64_t i = 0; i < 50; ++i) EXPECT_TRUE((idx[i] == i).any().item<bool>()) << i;
  // The brute-force 5 nearest of point 0.
  const torch::Tensor d = (x - x[0]).pow(2).sum(1);
  const torch::Tensor expected = std::get<0>(std::get<1>(d.topk(5, 0, false)).sort());
  EXPECT_TRUE(torch::equal(std::get<0>(idx[0].sort()), expected));
}

// Every row, in float and double, with ties (points on a coarse grid, some
// repeated; integer coordinates make both distance formulas exact) and a width that is no multiple of the selection's blocks of 16:
// the distances of the chosen neighbours are the k smallest, in ascending order.
TEST(EdgeConv, NeighboursAreTheKNearestOfEveryPoint) {
  torch::manual_seed(2);
  for (const auto dtype : {torch::kFloat32, torch::kFloat64}) {
    const torch::Tensor x = torch::cat({torch::randint(0, 6, {290, 3}), torch::zeros({3, 3})}).to(dtype);
    for (const int64_t k : {1, 5, 20})
      for (const bool among_themselves : {false, true}) {
        const torch::Tensor idx = among_themselves ? nearest_neighbours(x, k) : nearest_neighbours(x, x, k);
        const torch::Tensor d = (x.unsqueeze(1) - x.unsqueeze(0)).pow(2).sum(-1);  // [293, 293]
        const torch::Tensor chosen = d.gather(1, idx);
        const torch::Tensor expected = std::get<0>(d.topk(k, 1, /*largest=*/false, /*sorted=*/true));
        EXPECT_TRUE(torch::equal(chosen, expected)) << "k = " << k << ", among themselves " << among_themselves;
        EXPECT_TRUE(((idx >= 0) & (idx < 293)).all().item<bool>());
        EXPECT_EQ(std::get<0>(idx.sort(1)).diff(1).eq(0).sum().item<int64_t>(), 0) << "a neighbour twice, k = " << k;
      }
  }
}

// Points among themselves: the same neighbours, in the same order, as the
// queries against the points (150 features as in the second layer, small
// integers so that both are exact and ties are many; 300 points: strips of
// 128, 128 and 44), on one thread and on two.
TEST(EdgeConv, NeighboursAmongThemselvesMatchTheQueriesOnAnyThreadCount) {
  torch::manual_seed(4);
  const torch::Tensor x = torch::randint(-2, 3, {300, 150}, torch::kFloat64);
  const torch::Tensor expected = nearest_neighbours(x, x, 5);
  const int threads = at::get_num_threads();
  for (const int t : {1, 2}) {
    at::set_num_threads(t);
    EXPECT_TRUE(torch::equal(nearest_neighbours(x, 5), expected)) << t << " threads";
    EXPECT_TRUE(torch::equal(nearest_neighbours(x.to(torch::kFloat32), 5), expected)) << t << " threads, float";
    EXPECT_TRUE(torch::equal(nearest_neighbours(x.narrow(1, 0, 3), 5), nearest_neighbours(x.narrow(1, 0, 3), x.narrow(1, 0, 3), 5)))
        << t << " threads, 3 features";
  }
  at::set_num_threads(threads);
  EXPECT_TRUE((expected.select(1, 0) == torch::arange(300)).all().item<bool>());  // each point is its own nearest
}

TEST(EdgeConv, DirectAndEfficientAgreeInValueAndGradient) {
  torch::manual_seed(7);
  EdgeConvOptions o;
  o.in = 4;
  o.hidden = {9, 8};
  o.out = 6;
  EdgeConv conv(o);
  conv->to(torch::kFloat64);
  const torch::Tensor x0 = torch::randn({2, 40, 4}, torch::kFloat64);
  const torch::Tensor weights = torch::randn({2, 40, 6}, torch::kFloat64);

  torch::Tensor x1 = x0.clone().requires_grad_(true);
  const torch::Tensor direct = conv->forward_direct(x1);
  (direct * weights).sum().backward();
  std::vector<torch::Tensor> direct_grads{x1.grad().clone()};
  for (auto& p : conv->parameters()) direct_grads.push_back(p.grad().clone());
  conv->zero_grad();

  torch::Tensor x2 = x0.clone().requires_grad_(true);
  const torch::Tensor efficient = conv->forward_efficient(x2);
  (efficient * weights).sum().backward();
  std::vector<torch::Tensor> efficient_grads{x2.grad().clone()};
  for (auto& p : conv->parameters()) efficient_grads.push_back(p.grad().clone());

  ASSERT_EQ(direct.sizes(), (std::vector<int64_t>{2, 40, 6}));
  EXPECT_TRUE(torch::allclose(direct, efficient, 1e-10, 1e-12));
  ASSERT_EQ(direct_grads.size(), efficient_grads.size());
  for (std::size_t i = 0; i < direct_grads.size(); ++i)
    EXPECT_TRUE(torch::allclose(direct_grads[i], efficient_grads[i], 1e-9, 1e-11)) << "gradient " << i;
}

TEST(EdgeConv, ConcurrentInferenceEqualsSerial) {
  test::use_two_threads();
  torch::manual_seed(8);
  EdgeConv conv(EdgeConvOptions{});
  const torch::Tensor x = torch::randn({1, 300, 3});
  const torch::Tensor serial = conv->forward_direct(x);
  torch::NoGradGuard no_grad;
  const torch::Tensor blocks = conv->forward_efficient(x);
  EXPECT_TRUE(torch::allclose(serial, blocks, 1e-4, 1e-5));
}

TEST(Attention, WeightsAreSparseDistributionsAndCodesHaveTheirSize) {
  torch::manual_seed(2);
  AttentionPooling pool(153, 23, std::vector<int64_t>{153, 153}, 250);
  const torch::Tensor f = torch::randn({2, 100, 153});
  auto [codes, weights] = pool->forward(f);
  EXPECT_EQ(codes.sizes(), (std::vector<int64_t>{2, 23, 250}));
  EXPECT_EQ(weights.sizes(), (std::vector<int64_t>{2, 100, 23}));
  EXPECT_TRUE(torch::allclose(weights.sum(-1), torch::ones({2, 100}), 1e-5, 1e-5));
  EXPECT_GT((weights == 0).sum().item<int64_t>(), 0);
}

TEST(Mlp, NoActivationAfterTheLastLayer) {
  torch::manual_seed(4);
  Mlp mlp(std::vector<int64_t>{5, 8, 3});
  const torch::Tensor y = mlp->forward(torch::randn({200, 5}));
  EXPECT_LT(y.min().item<double>(), 0.0);  // a final ReLU would clamp at 0
}

TEST(NeuralTailor, PaperSizesGiveThePaperShapes) {
  torch::manual_seed(5);
  NeuralTailor model(NeuralTailorOptions{});
  int64_t parameters = 0;
  for (const auto& p : model->parameters()) parameters += p.numel();
  // EdgeConv 6-200-200-150 and 300-200-200-150, attention 153-153-153-23, Linear 153-250,
  // LSTM 3 x 250, Linear 250-(4 + 1 row logit), Linear 250-7, Linear 250-1 (presence).
  const int64_t expected = (6 * 200 + 200 + 200 * 200 + 200 + 200 * 150 + 150) +
                           (300 * 200 + 200 + 200 * 200 + 200 + 200 * 150 + 150) +
                           (153 * 153 + 153 + 153 * 153 + 153 + 153 * 23 + 23) + (153 * 250 + 250) +
                           3 * (4 * 250 * (250 + 250) + 2 * 4 * 250) + (250 * 5 + 5) + (250 * 7 + 7) + (250 + 1);
  EXPECT_EQ(parameters, expected);
  model->eval();
  torch::NoGradGuard no_grad;
  const ShapePrediction out = model->forward(torch::randn({2, 64, 3}));
  EXPECT_EQ(out.edges.sizes(), (std::vector<int64_t>{2, 23, 14, 4}));
  EXPECT_EQ(out.placement.sizes(), (std::vector<int64_t>{2, 23, 7}));
  EXPECT_EQ(out.rows.sizes(), (std::vector<int64_t>{2, 23, 14}));
  EXPECT_EQ(out.presence.sizes(), (std::vector<int64_t>{2, 23}));
  EXPECT_EQ(out.attention.sizes(), (std::vector<int64_t>{2, 64, 23}));
}

TEST(NeuralTailor, ForwardIsDeterministic) {
  // A random LSTM initial state (a pitfall of the authors' code) would change the output.
  torch::manual_seed(6);
  NeuralTailor model(test::small_neuraltailor());
  const torch::Tensor x = torch::randn({1, 40, 3});
  EXPECT_TRUE(torch::equal(model->forward(x).edges, model->forward(x).edges));
}

TEST(LstmBaseline, PlainAndStitchTagVariants) {
  torch::manual_seed(9);
  LstmBaselineOptions o;
  o.encoder = test::small_encoder(false);
  o.decoder.code = 20;
  o.decoder.hidden = 20;
  LstmBaseline plain(o);
  const torch::Tensor x = torch::randn({2, 30, 3});
  const ShapePrediction a = plain->forward(x);
  EXPECT_EQ(a.edges.sizes(), (std::vector<int64_t>{2, 23, 14, 4}));
  EXPECT_EQ(a.placement.sizes(), (std::vector<int64_t>{2, 23, 7}));
  EXPECT_FALSE(a.attention.defined());
  o.stitch_tags = true;
  LstmBaseline tagged(o);
  EXPECT_EQ(tagged->forward(x).edges.sizes(), (std::vector<int64_t>{2, 23, 14, 8}));
}

TEST(StitchMlp, PaperSizesAndProbabilities) {
  StitchMlp mlp;
  int64_t parameters = 0;
  for (const auto& p : mlp->parameters()) parameters += p.numel();
  EXPECT_EQ(parameters, 16 * 200 + 200 + 2 * (200 * 200 + 200) + 200 + 1);
  const torch::Tensor p = mlp->probability(torch::randn({10, 16}));
  EXPECT_EQ(p.sizes(), (std::vector<int64_t>{10}));
  EXPECT_TRUE(((p > 0) & (p < 1)).all().item<bool>());
}

// Only the chosen codes run through the LSTM: their outputs and the gradients
// of a loss on them are those of decoding every code; the others read as
// padding with no edges.
TEST(PanelDecoder, DecodesOnlyTheChosenCodesWithTheGradientsOfDecodingAll) {
  torch::manual_seed(21);
  PanelDecoderOptions o;
  o.code = 12;
  o.hidden = 10;
  o.layers = 2;
  o.max_edges = 6;
  PanelDecoder decoder(o);
  const torch::Tensor codes = torch::randn({7, 12});
  const torch::Tensor chosen = torch::tensor({1, 0, 1, 1, 0, 0, 1}).to(torch::kBool);
  const torch::Tensor rows = chosen.nonzero().squeeze(1), others = (~chosen).nonzero().squeeze(1);

  auto loss_and_gradients = [&](const PanelOutput& out) {
    const torch::Tensor m = chosen.to(torch::kFloat32);
    const torch::Tensor loss = (out.edges.pow(2).sum({1, 2}) * m).sum() + (out.rows.sigmoid().sum(1) * m).sum() +
                               out.presence.sum() + out.placement.pow(2).sum();
    decoder->zero_grad();
    loss.backward();
    std::vector<torch::Tensor> grads;
    for (const auto& p : decoder->parameters()) grads.push_back(p.grad().clone());
    return std::make_pair(loss.item<double>(), grads);
  };
  const PanelOutput all = decoder->forward(codes);
  const PanelOutput some = decoder->forward(codes, chosen);
  EXPECT_TRUE(torch::allclose(some.edges.index_select(0, rows), all.edges.index_select(0, rows), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(some.rows.index_select(0, rows), all.rows.index_select(0, rows), 1e-5, 1e-6));
  EXPECT_TRUE(torch::equal(some.edges.index_select(0, others), torch::zeros({3, 6, 4})));
  EXPECT_TRUE(torch::equal(some.rows.index_select(0, others),
                           torch::full({3, 6}, float(PanelDecoderImpl::kUndecodedRowLogit))));
  EXPECT_TRUE(torch::equal(some.presence, all.presence));
  EXPECT_TRUE(torch::equal(some.placement, all.placement));

  const auto [loss_all, grads_all] = loss_and_gradients(all);
  const auto [loss_some, grads_some] = loss_and_gradients(some);
  EXPECT_NEAR(loss_some, loss_all, 1e-5 * std::abs(loss_all));
  ASSERT_EQ(grads_some.size(), grads_all.size());
  for (size_t i = 0; i < grads_all.size(); ++i) {
    EXPECT_GT(grads_all[i].abs().max().item<double>(), 0) << "parameter " << i;
    EXPECT_TRUE(torch::allclose(grads_some[i], grads_all[i], 1e-4, 1e-6)) << "parameter " << i;
  }
}

// decode_present decodes exactly the slots the read-out takes: a group's slots
// together, by the group's mean presence.
TEST(PanelDecoder, DecodePresentDecodesTheSlotsTheReadOutTakes) {
  torch::manual_seed(22);
  ShapeModel model(NeuralTailor(test::small_neuraltailor(6)));
  model.module().eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor codes = torch::randn({2, 6, 24}) * 3;
  PresenceGroups groups;
  groups.groups = {{1, 4}};
  PredictionReading reading;
  const ShapePrediction all = model.decode(codes);
  const ShapePrediction present = decode_present(model, codes, groups, reading);
  int decoded = 0;
  for (int64_t b = 0; b < 2; ++b) {
    const std::vector<bool> take = present_slots(all.presence[b], groups, reading.presence_threshold);
    EXPECT_EQ(take[1], take[4]);
    for (int64_t s = 0; s < 6; ++s) {
      const torch::Tensor mine = present.edges[b][s], full = all.edges[b][s];
      if (take[size_t(s)]) {
        ++decoded;
        EXPECT_TRUE(torch::allclose(mine, full, 1e-5, 1e-6)) << b << " " << s;
      } else {
        EXPECT_TRUE(torch::equal(mine, torch::zeros_like(mine))) << b << " " << s;
      }
    }
  }
  EXPECT_GT(decoded, 0);
  EXPECT_LT(decoded, 12);
}

}  // namespace
}  // namespace nt::nn
