// SPDX-License-Identifier: BSD-3-Clause
#include "nn/point_placement.hpp"

#include "garment/placement.hpp"

#include <Eigen/Cholesky>

#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace nt::nn {

namespace {

// The middle of the box, at z = 0.
Eigen::Vector3d box_middle(const Panel& panel) {
  const auto [low, high] = panel_box(panel);
  const Eigen::Vector2d m = 0.5 * (low + high);
  return {m.x(), m.y(), 0.0};
}

std::optional<int> class_slot(const Panel& panel, const PanelClasses& classes) {
  return classes.index_of(panel.panel_class.empty() ? panel.name : panel.panel_class);
}

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Sample b of a [B, rows, cols] tensor as a double matrix.
RowMajor matrix_of(const torch::Tensor& batch, int64_t b) {
  const torch::Tensor t = batch[b].to(torch::kFloat64).contiguous();
  return Eigen::Map<const RowMajor>(t.data_ptr<double>(), t.size(0), t.size(1));
}

// Calls f(sample index, points cm [N, 3], probabilities [N, P]) for each
// sample, with the segmenter on its first `points`, in batches of 32.
template <class F>
void for_each_segmented(const ShapeModel& shape, const ShapeModelInfo& info, const PointSegmenter& segmenter,
                        const std::vector<TrainingSample>& samples, int points, F&& f) {
  torch::NoGradGuard no_grad;
  constexpr size_t kBatch = 32;
  for (size_t first = 0; first < samples.size(); first += kBatch) {
    const size_t last = std::min(samples.size(), first + kBatch);
    std::vector<torch::Tensor> clouds;
    for (size_t i = first; i < last; ++i) clouds.push_back(fixed_points(samples[i], points));
    const torch::Tensor cm = torch::stack(clouds);
    const torch::Tensor p =
        point_class_probabilities(shape, segmenter, info.stats.standardize_points(cm).to(torch::kFloat32));
    for (size_t i = first; i < last; ++i) f(i, matrix_of(cm, int64_t(i - first)), matrix_of(p, int64_t(i - first)));
  }
}

}  // namespace

torch::Tensor point_class_probabilities(const ShapeModel& shape, const PointSegmenter& segmenter,
                                        const torch::Tensor& standardized_points) {
  return torch::softmax(segmenter.ptr()->forward(shape.point_features(standardized_points)), -1);
}

PointCentroids point_centroids(const Eigen::MatrixX3d& points, const Eigen::MatrixXd& probabilities) {
  if (points.rows() != probabilities.rows())
    throw std::invalid_argument("point_centroids: " + std::to_string(points.rows()) + " points but probabilities for " +
                                std::to_string(probabilities.rows()));
  PointCentroids c;
  c.mass = probabilities.colwise().sum().transpose();
  c.centroid = probabilities.transpose() * points;                        // [P, 3]: sum_n w[n, p] x[n]
  c.spread = probabilities.transpose() * points.array().square().matrix();  // sum_n w[n, p] x[n]^2
  for (Eigen::Index p = 0; p < c.centroid.rows(); ++p) {
    if (!(c.mass(p) > 0)) continue;
    c.centroid.row(p) /= c.mass(p);
    c.spread.row(p) = (c.spread.row(p) / c.mass(p) - c.centroid.row(p).array().square().matrix()).cwiseMax(0).cwiseSqrt();
  }
  return c;
}

Eigen::Vector3d placement_offset(const Panel& panel, const Eigen::Vector3d& centroid) {
  const Eigen::Matrix3d r = panel_rotation(panel);
  return r.transpose() * (r * box_middle(panel) + panel.translation - centroid);
}

OffsetTerms offset_terms(const Panel& panel, const Eigen::Vector3d& spread) {
  const auto [low, high] = panel_box(panel);
  OffsetTerms x;
  x << high.x() - low.x(), high.y() - low.y(), spread.x(), spread.y(), spread.z(), 1.0;
  return x;
}

Eigen::Vector3d translation_from_points(const Panel& shape_and_rotation, const PointCentroids& c, int slot,
                                        const OffsetMatrix& offset) {
  const Eigen::Matrix3d r = panel_rotation(shape_and_rotation);
  const Eigen::Vector3d d = offset * offset_terms(shape_and_rotation, c.spread.row(slot).transpose());
  return c.centroid.row(slot).transpose() + r * d - r * box_middle(shape_and_rotation);
}

OffsetMatrix fit_offset(const std::vector<std::pair<OffsetTerms, Eigen::Vector3d>>& terms_and_offsets, double damping) {
  if (terms_and_offsets.empty()) throw std::invalid_argument("fit_offset: no panels");
  Eigen::Matrix<double, 6, 6> xtx = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 3> xtd = Eigen::Matrix<double, 6, 3>::Zero();
  for (const auto& [x, d] : terms_and_offsets) {
    xtx += x * x.transpose();
    xtd += x * d.transpose();
  }
  const double n = double(terms_and_offsets.size());
  for (int i = 0; i + 1 < int(xtx.rows()); ++i) xtx(i, i) += damping * n;
  return xtx.ldlt().solve(xtd).transpose();  // M^T = (X^T X + damping)^-1 X^T D
}

int place_by_points(Pattern& pattern, const PanelClasses& classes, const PointCentroids& centroids,
                    const std::map<std::string, OffsetMatrix>& offsets, double weight) {
  int moved = 0;
  for (Panel& panel : pattern.panels) {
    const std::optional<int> slot = class_slot(panel, classes);
    if (!slot || *slot >= centroids.mass.size() || centroids.mass(*slot) < kMinPointMass) continue;
    const auto offset = offsets.find(classes.name(*slot));
    if (offset == offsets.end()) continue;
    const Eigen::Vector3d t = translation_from_points(panel, centroids, *slot, offset->second);
    panel.translation = (1 - weight) * panel.translation + weight * t;
    ++moved;
  }
  return moved;
}

std::map<std::string, OffsetMatrix> fit_placement_offsets(const ShapeModel& shape, const ShapeModelInfo& info,
                                                          const PointSegmenter& segmenter,
                                                          const std::vector<TrainingSample>& samples, int points) {
  const size_t P = size_t(info.classes.size());
  std::vector<std::vector<std::pair<OffsetTerms, Eigen::Vector3d>>> pairs(P);
  for_each_segmented(shape, info, segmenter, samples, points,
                     [&](size_t i, const Eigen::MatrixX3d& cm, const Eigen::MatrixXd& probabilities) {
                       const PointCentroids c = point_centroids(cm, probabilities);
                       for (Panel panel : samples[i].truth.panels) {
                         const std::optional<int> slot = class_slot(panel, info.classes);
                         if (!slot || c.mass(*slot) < kMinPointMass) continue;
                         panel.translation -= samples[i].centroid;  // into the networks' frame, as the points are
                         pairs[size_t(*slot)].emplace_back(offset_terms(panel, c.spread.row(*slot).transpose()),
                                                           placement_offset(panel, c.centroid.row(*slot).transpose()));
                       }
                     });
  std::map<std::string, OffsetMatrix> offsets;
  for (size_t p = 0; p < P; ++p)
    if (!pairs[p].empty()) offsets[info.classes.name(int(p))] = fit_offset(pairs[p]);
  return offsets;
}

double segmentation_accuracy(const ShapeModel& shape, const ShapeModelInfo& info, const PointSegmenter& segmenter,
                             const std::vector<TrainingSample>& samples, int points) {
  int64_t right = 0, counted = 0;
  for_each_segmented(shape, info, segmenter, samples, points,
                     [&](size_t i, const Eigen::MatrixX3d&, const Eigen::MatrixXd& probabilities) {
                       const torch::Tensor slots = samples[i].point_slots.narrow(0, 0, points).contiguous();
                       const int64_t* slot = slots.data_ptr<int64_t>();
                       for (Eigen::Index n = 0; n < probabilities.rows(); ++n) {
                         if (slot[n] < 0) continue;
                         Eigen::Index best = 0;
                         probabilities.row(n).maxCoeff(&best);
                         right += best == slot[n];
                         ++counted;
                       }
                     });
  return counted ? double(right) / double(counted) : 0.0;
}

TrainedSegmenter train_point_segmenter(const ShapeModel& shape, const ShapeModelInfo& info,
                                       const std::vector<TrainingSample>& training,
                                       const std::vector<TrainingSample>& validation, int points,
                                       const SegmenterTraining& options,
                                       const std::function<void(const std::string&)>& progress) {
  if (training.empty() || validation.empty())
    throw std::invalid_argument("train_point_segmenter: needs training and validation garments");
  for (const auto* set : {&training, &validation})
    for (const TrainingSample& s : *set)
      if (!s.point_slots.defined())
        throw std::invalid_argument(s.id + ": no point classes (load the samples with DataOptions::point_slots)");
  const auto start = std::chrono::steady_clock::now();
  torch::manual_seed(options.seed);
  PointSegmenterOptions o;
  o.features = shape.point_feature_size();
  o.hidden = options.hidden;
  o.panel_classes = info.classes.size();
  o.garment_context = options.garment_context;
  PointSegmenter model(o);
  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(options.learning_rate));
  std::mt19937_64 rng(options.seed);
  PointDraw draw;
  draw.points = points;
  draw.jitter_cm = options.jitter_cm;
  draw.rng = &rng;
  std::vector<int> order(training.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);

  TrainedSegmenter best;
  best.validation_accuracy = -1;
  nlohmann::ordered_json epochs = nlohmann::ordered_json::array();
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    std::shuffle(order.begin(), order.end(), rng);
    model->train();
    double loss_sum = 0;
    int batches = 0;
    for (size_t first = 0; first < order.size(); first += size_t(options.batch)) {
      const std::vector<int> chosen(order.begin() + long(first),
                                    order.begin() + long(std::min(order.size(), first + size_t(options.batch))));
      torch::Tensor slots;
      const torch::Tensor x = batch_points(training, chosen, info.stats, draw, &slots).to(torch::kFloat32);
      torch::Tensor features;
      {
        torch::NoGradGuard frozen;
        features = shape.point_features(x);
      }
      const torch::Tensor logits = model->forward(features);
      const torch::Tensor loss = torch::nn::functional::cross_entropy(
          logits.reshape({-1, o.panel_classes}), slots.reshape({-1}),
          torch::nn::functional::CrossEntropyFuncOptions().ignore_index(-1));
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    model->eval();
    const double accuracy = segmentation_accuracy(shape, info, model, validation, points);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char line[160];
    std::snprintf(line, sizeof line, "epoch %d/%d: loss %.4f, validation accuracy %.2f %% (%.0f s)", epoch,
                  options.epochs, loss_sum / std::max(1, batches), 100 * accuracy, seconds);
    if (progress) progress(line);
    epochs.push_back({{"epoch", epoch}, {"loss", loss_sum / std::max(1, batches)}, {"validation_accuracy", accuracy}});
    if (accuracy > best.validation_accuracy) {
      best.validation_accuracy = accuracy;
      best.model = PointSegmenter(o);
      torch::NoGradGuard no_grad;
      const auto from = model->named_parameters();
      for (auto& p : best.model->named_parameters()) p.value().copy_(from[p.key()]);
      best.model->eval();
    }
  }
  for (int p = 0; p < info.classes.size(); ++p) best.info.classes.push_back(info.classes.name(p));
  best.info.offsets = fit_placement_offsets(shape, info, best.model, validation, points);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  best.info.training_json = nlohmann::ordered_json{{"training_garments", training.size()},
                                                   {"validation_garments", validation.size()},
                                                   {"points", points},
                                                   {"epochs", options.epochs},
                                                   {"batch", options.batch},
                                                   {"learning_rate", options.learning_rate},
                                                   {"jitter_cm", options.jitter_cm},
                                                   {"seed", options.seed},
                                                   {"validation_accuracy", best.validation_accuracy},
                                                   {"seconds", seconds},
                                                   {"log", epochs}}
                                .dump();
  return best;
}

}  // namespace nt::nn
