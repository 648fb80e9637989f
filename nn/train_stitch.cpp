#include "nn/train_stitch.hpp"

#include "nn/loss_log.hpp"
#include "nn/one_cycle.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

namespace nt::nn {
namespace {

using Key = std::pair<std::string, int>;

std::pair<Key, Key> ordered(Key a, Key b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); }

const Panel* panel_of_class(const Pattern& p, const std::string& cls) {
  for (const auto& panel : p.panels)
    if (panel.panel_class == cls) return &panel;
  return nullptr;
}

StitchModelInfo fit_feature_range(const std::vector<StitchExample>& examples) {
  StitchModelInfo info;
  EdgeFeature lo = EdgeFeature::Constant(1e300), hi = EdgeFeature::Constant(-1e300);
  for (const auto& ex : examples)
    for (const auto& panel : ex.predicted.panels)
      for (size_t e = 0; e < panel.edges.size(); ++e) {
        for (const EdgeFeature& f : {edge_feature(panel, int(e)), flipped(edge_feature(panel, int(e)))}) {
          lo = lo.cwiseMin(f);
          hi = hi.cwiseMax(f);
        }
      }
  for (int d = 0; d < 16; ++d) {
    const double l = lo[d % 8] < 1e299 ? lo[d % 8] : 0, range = hi[d % 8] - lo[d % 8];
    info.feature_min[size_t(d)] = l;
    info.feature_range[size_t(d)] = range > 1e-9 && range < 1e299 ? range : 1.0;
  }
  return info;
}

// Features [2 * pairs_per_pattern, 16] and labels of one pattern's training pairs.
void sample_pairs(const StitchExample& ex, const StitchModelInfo& info, int count, std::mt19937_64& rng,
                  std::vector<float>& features, std::vector<float>& labels) {
  const auto pairs = cross_panel_pairs(ex.predicted);
  std::vector<const EdgePair*> pos, neg;
  for (const auto& p : pairs)
    (ex.stitched.count(ordered({p.a.panel, p.a.edge}, {p.b.panel, p.b.edge})) ? pos : neg).push_back(&p);
  std::bernoulli_distribution coin(0.5);
  auto emit = [&](const EdgePair& p, float label) {
    EdgeFeature a = edge_feature(*ex.predicted.find(p.a.panel), p.a.edge);
    EdgeFeature b = edge_feature(*ex.predicted.find(p.b.panel), p.b.edge);
    if (coin(rng)) a = flipped(a);  // edges have no preferred direction
    if (coin(rng)) b = flipped(b);
    if (coin(rng)) std::swap(a, b);  // nor a pair an order
    for (int d = 0; d < 8; ++d) features.push_back(float((a[d] - info.feature_min[size_t(d)]) / info.feature_range[size_t(d)]));
    for (int d = 0; d < 8; ++d) features.push_back(float((b[d] - info.feature_min[size_t(d + 8)]) / info.feature_range[size_t(d + 8)]));
    labels.push_back(label);
  };
  for (const auto* group : {&pos, &neg}) {
    if (group->empty()) continue;
    std::uniform_int_distribution<size_t> pick(0, group->size() - 1);
    for (int k = 0; k < count; ++k) emit(*(*group)[pick(rng)], group == &pos ? 1.f : 0.f);
  }
}

}  // namespace

StitchExample label_prediction(const Pattern& truth, const Pattern& predicted, const std::string& type) {
  StitchExample ex{type, predicted, {}};
  for (const auto& s : truth.stitches) {
    const Panel* ta = truth.find(s.a.panel);
    const Panel* tb = truth.find(s.b.panel);
    if (!ta || !tb) continue;
    const Panel* pa = panel_of_class(predicted, ta->panel_class);
    const Panel* pb = panel_of_class(predicted, tb->panel_class);
    if (!pa || !pb || pa == pb || s.a.edge >= int(pa->edges.size()) || s.b.edge >= int(pb->edges.size())) continue;
    ex.stitched.insert(ordered({pa->name, s.a.edge}, {pb->name, s.b.edge}));
  }
  return ex;
}

StitchScores score_stitches(StitchMlp& model, const StitchModelInfo& info, const std::vector<StitchExample>& examples) {
  StitchScores s;
  double precision = 0, recall = 0;
  for (const auto& ex : examples) {
    const auto found = predict_stitches(model, info, ex.predicted);
    int correct = 0;
    for (const auto& st : found) correct += int(ex.stitched.count(ordered({st.a.panel, st.a.edge}, {st.b.panel, st.b.edge})));
    precision += found.empty() ? (ex.stitched.empty() ? 1.0 : 0.0) : double(correct) / double(found.size());
    recall += ex.stitched.empty() ? 1.0 : double(correct) / double(ex.stitched.size());
    ++s.patterns;
  }
  if (s.patterns) {
    s.precision = precision / s.patterns;
    s.recall = recall / s.patterns;
  }
  return s;
}

StitchTrainingResult train_stitch_model(const StitchTrainingOptions& o, const std::vector<StitchExample>& train,
                                        const std::vector<StitchExample>& validation, const std::filesystem::path& output) {
  if (train.empty()) throw std::invalid_argument("no training patterns for the stitch model");
  std::filesystem::create_directories(output);
  torch::manual_seed(o.seed);
  StitchModelInfo info = fit_feature_range(train);
  info.training_json = o.recipe_json;
  StitchMlp model{StitchMlpOptions{}};
  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(o.max_lr));
  const long batches_per_epoch = long((train.size() + size_t(o.patterns_per_batch) - 1) / size_t(o.patterns_per_batch));
  OneCycle schedule{o.max_lr, 0.3, 25, 1e4, std::max(1L, batches_per_epoch * o.epochs)};
  LossLog log(output);
  std::mt19937_64 rng(o.seed);
  StitchTrainingResult result;
  double best_f1 = -1, seconds = 0;
  long step = 0;
  int stale = 0;
  std::vector<size_t> order(train.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    std::shuffle(order.begin(), order.end(), rng);
    model->train();
    double loss_sum = 0, lr = 0;
    long n = 0;
    for (size_t i = 0; i < order.size(); i += size_t(o.patterns_per_batch)) {
      std::vector<float> features, labels;
      for (size_t j = i; j < std::min(order.size(), i + size_t(o.patterns_per_batch)); ++j)
        sample_pairs(train[order[j]], info, o.pairs_per_pattern, rng, features, labels);
      if (labels.empty()) continue;
      lr = schedule.at(step++);
      for (auto& g : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
      const auto x = torch::from_blob(features.data(), {long(labels.size()), 16}, torch::kFloat32);
      const auto y = torch::from_blob(labels.data(), {long(labels.size())}, torch::kFloat32);
      const auto loss = torch::binary_cross_entropy_with_logits(model->forward(x).reshape({-1}), y);
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      loss_sum += loss.item<double>() * double(labels.size());
      n += long(labels.size());
    }
    const StitchScores val = score_stitches(model, info, validation.empty() ? train : validation);
    const double f1 = val.precision + val.recall > 0 ? 2 * val.precision * val.recall / (val.precision + val.recall) : 0;
    EpochRecord r;
    r.epoch = epoch;
    r.lr = lr;
    r.train_total = n ? loss_sum / double(n) : 0;
    r.validation_total = 1 - f1;  // plotted as a loss: lower is better
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    seconds += r.seconds;
    log.add(r);
    if (f1 > best_f1) {
      best_f1 = f1;
      result.best = val;
      result.best_epoch = epoch;
      stale = 0;
      save_model(output / "model", model, info);
    } else {
      ++stale;
    }
    if (o.progress)
      std::fprintf(stderr, "stitch epoch %d/%d  loss %.4f  validation precision %.3f recall %.3f  %.1f s\n", epoch + 1,
                   o.epochs, r.train_total, val.precision, val.recall, r.seconds);
    result.epochs_run = epoch + 1;
    if (stale >= o.patience) break;
  }
  result.hours = seconds / 3600;
  return result;
}

}  // namespace nt::nn
