// SPDX-License-Identifier: BSD-3-Clause
#include "nn/train_stitch.hpp"

#include "garment/geometry.hpp"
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

// Min-max statistics of the model's inputs over the training patterns: of the
// edge features both ways round, and (kGeometryInputs) of the edge lengths, the
// relative length difference (0 to 1) and the distance of every pair.
StitchModelInfo fit_feature_range(const std::vector<StitchExample>& examples, int inputs) {
  StitchModelInfo info;
  EdgeFeature lo = EdgeFeature::Constant(1e300), hi = EdgeFeature::Constant(-1e300);
  double shortest = 1e300, longest = -1e300, farthest = 0;
  for (const auto& ex : examples)
    for (const auto& panel : ex.predicted.panels)
      for (size_t e = 0; e < panel.edges.size(); ++e) {
        for (const EdgeFeature& f : {edge_feature(panel, int(e)), flipped(edge_feature(panel, int(e)))}) {
          lo = lo.cwiseMin(f);
          hi = hi.cwiseMax(f);
        }
        if (inputs == kGeometryInputs) {
          const double l = edge_length(panel, int(e));
          shortest = std::min(shortest, l);
          longest = std::max(longest, l);
        }
      }
  if (inputs == kGeometryInputs)
    for (const auto& ex : examples) {
      std::vector<std::vector<EdgeFeature>> edges;  // per panel
      for (const auto& panel : ex.predicted.panels) {
        edges.emplace_back();
        for (size_t e = 0; e < panel.edges.size(); ++e) edges.back().push_back(edge_feature(panel, int(e)));
      }
      for (size_t p = 0; p < edges.size(); ++p)
        for (size_t q = p + 1; q < edges.size(); ++q)
          for (const EdgeFeature& a : edges[p])
            for (const EdgeFeature& b : edges[q]) farthest = std::max(farthest, edge_distance(a, b));
    }
  info.feature_min.assign(size_t(inputs), 0.0);
  info.feature_range.assign(size_t(inputs), 1.0);
  auto set = [&](int d, double l, double h) {
    const double range = h - l;
    info.feature_min[size_t(d)] = l < 1e299 ? l : 0;
    info.feature_range[size_t(d)] = range > 1e-9 && range < 1e299 ? range : 1.0;
  };
  for (int d = 0; d < 16; ++d) set(d, lo[d % 8], hi[d % 8]);
  if (inputs == kGeometryInputs) {
    set(16, shortest, longest);
    set(17, shortest, longest);
    set(18, 0, 1);
    set(19, 0, farthest);
  }
  return info;
}

// How far apart two edges of a pattern lie in 3D (edge_distance).
double pair_distance(const Pattern& pattern, const EdgePair& p) {
  return edge_distance(edge_feature(*pattern.find(p.a.panel), p.a.edge),
                       edge_feature(*pattern.find(p.b.panel), p.b.edge));
}

// Features [2 * pairs_per_pattern, inputs] and labels of one pattern's training pairs.
void sample_pairs(const StitchExample& ex, const StitchModelInfo& info, int count, double hard_share,
                  std::mt19937_64& rng, std::vector<float>& features, std::vector<float>& labels) {
  const auto pairs = cross_panel_pairs(ex.predicted);
  std::vector<const EdgePair*> pos, neg;
  for (const auto& p : pairs)
    (ex.stitched.count(ordered({p.a.panel, p.a.edge}, {p.b.panel, p.b.edge})) ? pos : neg).push_back(&p);
  // The hard negatives: the non-stitched pairs nearest in 3D, three per stitched pair.
  std::vector<std::pair<double, const EdgePair*>> by_distance;
  for (const EdgePair* p : neg) by_distance.emplace_back(pair_distance(ex.predicted, *p), p);
  const size_t hard_count = std::min(by_distance.size(), std::max<size_t>(1, 3 * pos.size()));
  std::partial_sort(by_distance.begin(), by_distance.begin() + long(hard_count), by_distance.end(),
                    [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<const EdgePair*> hard;
  for (size_t k = 0; k < hard_count; ++k) hard.push_back(by_distance[k].second);
  std::bernoulli_distribution coin(0.5), take_hard(hard_share);
  const int inputs = int(info.feature_min.size());
  auto emit = [&](const EdgePair& p, float label) {
    const Panel &pa = *ex.predicted.find(p.a.panel), &pb = *ex.predicted.find(p.b.panel);
    EdgeFeature a = edge_feature(pa, p.a.edge);
    EdgeFeature b = edge_feature(pb, p.b.edge);
    const bool lengths = inputs == kGeometryInputs;
    double la = lengths ? edge_length(pa, p.a.edge) : 0, lb = lengths ? edge_length(pb, p.b.edge) : 0;
    if (coin(rng)) a = flipped(a);  // edges have no preferred direction
    if (coin(rng)) b = flipped(b);
    if (coin(rng)) std::swap(a, b), std::swap(la, lb);  // nor a pair an order
    double raw[kGeometryInputs];
    raw_pair_inputs(a, la, b, lb, inputs, raw);
    for (int d = 0; d < inputs; ++d)
      features.push_back(float((raw[d] - info.feature_min[size_t(d)]) / info.feature_range[size_t(d)]));
    labels.push_back(label);
  };
  if (!pos.empty()) {
    std::uniform_int_distribution<size_t> pick(0, pos.size() - 1);
    for (int k = 0; k < count; ++k) emit(*pos[pick(rng)], 1.f);
  }
  if (!neg.empty()) {
    std::uniform_int_distribution<size_t> pick(0, neg.size() - 1), pick_hard(0, hard.empty() ? 0 : hard.size() - 1);
    for (int k = 0; k < count; ++k)
      emit(!hard.empty() && take_hard(rng) ? *hard[pick_hard(rng)] : *neg[pick(rng)], 0.f);
  }
}

}  // namespace

StitchExample label_prediction(const Pattern& truth, const Pattern& predicted, const std::string& type) {
  StitchExample ex{type, predicted, {}, class_set(truth) == class_set(predicted)};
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

StitchScores score_stitches(StitchMlp& model, const StitchModelInfo& info, const std::vector<StitchExample>& examples,
                            double threshold) {
  StitchScores s;
  model->eval();
  double precision = 0, recall = 0;
  for (const auto& ex : examples) {
    const auto found = predict_stitches(model, info, ex.predicted, threshold);
    int correct = 0;
    for (const auto& st : found)
      correct += int(ex.stitched.count(ordered({st.a.panel, st.a.edge}, {st.b.panel, st.b.edge})));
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

namespace {
double f1(const StitchScores& s) {
  return s.precision + s.recall > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0;
}
}  // namespace

double tune_stitch_threshold(StitchMlp& model, const StitchModelInfo& info,
                             const std::vector<StitchExample>& examples) {
  double best = 0.5, best_f1 = -1;
  for (int k = 1; k <= 19; ++k) {
    const double t = 0.05 * k;
    const double score = f1(score_stitches(model, info, examples, t));
    if (score > best_f1 + 1e-12) best_f1 = score, best = t;
  }
  return best;
}

StitchTrainingResult train_stitch_model(const StitchTrainingOptions& o, const std::vector<StitchExample>& train,
                                        const std::vector<StitchExample>& validation,
                                        const std::filesystem::path& output) {
  if (train.empty()) throw std::invalid_argument("no training patterns for the stitch model");
  std::filesystem::create_directories(output);
  torch::manual_seed(o.seed);
  StitchModelInfo info = fit_feature_range(train, o.inputs);
  info.training_json = o.recipe_json;
  // The kinds of seam the training garments have, on the predicted panels.
  // Per class set, from the predictions that have their garment's classes.
  for (const StitchExample& ex : train) {
    std::set<SeamKind>* same = ex.classes_right ? &info.garment_seams[class_set(ex.predicted)] : nullptr;
    for (const auto& [a, b] : ex.stitched) {
      const SeamKind k = seam_kind(ex.predicted, {a.first, a.second}, {b.first, b.second});
      info.seams.insert(k);
      if (same) same->insert(k);
    }
  }
  StitchMlpOptions sizes;
  sizes.in = o.inputs;
  StitchMlp model{sizes};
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
        sample_pairs(train[order[j]], info, o.pairs_per_pattern, o.hard_negatives, rng, features, labels);
      if (labels.empty()) continue;
      lr = schedule.at(step++);
      for (auto& g : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
      const auto x = torch::from_blob(features.data(), {long(labels.size()), long(o.inputs)}, torch::kFloat32);
      const auto y = torch::from_blob(labels.data(), {long(labels.size())}, torch::kFloat32);
      const auto loss = torch::binary_cross_entropy_with_logits(model->forward(x).reshape({-1}), y);
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      loss_sum += loss.item<double>() * double(labels.size());
      n += long(labels.size());
    }
    const StitchScores val = score_stitches(model, info, validation.empty() ? train : validation, info.threshold);
    const double val_f1 = f1(val);
    EpochRecord r;
    r.epoch = epoch;
    r.lr = lr;
    r.train_total = n ? loss_sum / double(n) : 0;
    r.validation_total = 1 - val_f1;  // plotted as a loss: lower is better
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    seconds += r.seconds;
    log.add(r);
    if (val_f1 > best_f1) {
      best_f1 = val_f1;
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
  // The threshold, tuned on validation for the best epoch's model.
  LoadedStitchMlp best = load_stitch_mlp(output / "model");
  const auto& tuning = validation.empty() ? train : validation;
  best.info.threshold = tune_stitch_threshold(best.model, best.info, tuning);
  save_model(output / "model", best.model, best.info);
  result.threshold = best.info.threshold;
  result.best = score_stitches(best.model, best.info, tuning, best.info.threshold);
  if (o.progress)
    std::fprintf(stderr, "stitch threshold %.2f (tuned on validation): precision %.3f recall %.3f\n", result.threshold,
                 result.best.precision, result.best.recall);
  result.hours = seconds / 3600;
  return result;
}

}  // namespace nt::nn
