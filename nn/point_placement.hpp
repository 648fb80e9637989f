// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Panel placement from the points each panel class holds.
//
// A point segmenter (nn/models.hpp) reads, from a trained shape model's
// per-point features (kept frozen), which panel class each point lies on. The
// centroid s of a class's points (weighted by their probabilities) lies, on
// the training garments, at a nearly constant offset from the middle m of the
// panel's 2D bounding box placed in 3D, in the panel's own frame:
// d = R^T (R [m, 0] + T - s), which grows with the panel's size (a skirt
// panel's points lie mostly towards its wider hem). With each class's
// d = M x, x = [w, h, sx, sy, sz, 1] of the box's width and height and the
// spread of the class's points (least squares on validation garments, kept in
// the segmenter's model.json), a decoded panel, with its own shape and
// rotation, is placed at
//
//   T_points = s + R M x - R [m, 0]
//
// which follows where the garment's points are, where the network's own
// translation follows where the training garments had that panel (a skirt
// under a shorter top than any training garment's keeps its waist where its
// points are).
//
//   torch::Tensor p = nn::point_class_probabilities(shape, segmenter, standardized);  // [B, N, P]
//   nn::PointCentroids c = nn::point_centroids(points_cm, probabilities_of_one);
//   nn::place_by_points(pattern, classes, c, info.offsets, 0.5);

#include "garment/panel_classes.hpp"
#include "garment/pattern.hpp"
#include "nn/model_file.hpp"
#include "nn/shape_model.hpp"
#include "nn/training_data.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace nt::nn {

// Per point, the probability of each panel class: softmax of the segmenter's
// logits on the shape model's features of standardized points [B, N, 3].
torch::Tensor point_class_probabilities(const ShapeModel& shape, const PointSegmenter& segmenter,
                                        const torch::Tensor& standardized_points);

// Per panel class: the probability-weighted mean of the points, their
// standard deviation per axis and the summed probability (how many points'
// worth the class holds).
struct PointCentroids {
  Eigen::MatrixX3d centroid;  // [P, 3]
  Eigen::MatrixX3d spread;    // [P, 3]
  Eigen::VectorXd mass;       // [P]
};

// points [N, 3] (cm, the networks' frame), probabilities [N, P]. Throws
// std::invalid_argument when the row counts differ.
PointCentroids point_centroids(const Eigen::MatrixX3d& points, const Eigen::MatrixXd& probabilities);

// A panel whose class holds fewer points' worth than this keeps the network's translation.
constexpr double kMinPointMass = 3.0;

// d = R^T (R [m, 0] + T - s) of a placed panel and its class's centroid s.
Eigen::Vector3d placement_offset(const Panel& panel, const Eigen::Vector3d& centroid);
// x = [w, h, sx, sy, sz, 1]: the panel's 2D bounding box, its class's points' spread.
using OffsetTerms = Eigen::Matrix<double, 6, 1>;
OffsetTerms offset_terms(const Panel& panel, const Eigen::Vector3d& spread);
// The translation that puts the panel's shape, under its rotation, at its
// class's offset from the class's points c (row `slot`): s + R M x - R [m, 0].
Eigen::Vector3d translation_from_points(const Panel& shape_and_rotation, const PointCentroids& c, int slot,
                                        const OffsetMatrix& offset);

// The least-squares M of d = M x over (terms, offset) pairs, all but the
// constant term damped (ridge `damping`, cm^2 per pair) so that a class with
// few or same-sized panels gets about its mean offset.
OffsetMatrix fit_offset(const std::vector<std::pair<OffsetTerms, Eigen::Vector3d>>& terms_and_offsets,
                        double damping = 4.0);

// Every panel whose class has an offset and at least kMinPointMass of points
// is moved to (1 - weight) T + weight T_points; the others stay. Returns how
// many panels moved.
int place_by_points(Pattern& pattern, const PanelClasses& classes, const PointCentroids& centroids,
                    const std::map<std::string, OffsetMatrix>& offsets, double weight);

// How the segmenter is trained: `epochs` passes over the training garments,
// each drawing `points` of every garment's dense cloud afresh with jitter
// (as the shape model's training does), cross-entropy against the class each
// point lies on; the epoch with the best validation accuracy is kept.
struct SegmenterTraining {
  int epochs = 20;
  int batch = 32;
  int64_t hidden = 128;
  bool garment_context = false;  // PointSegmenterOptions
  double learning_rate = 3e-3;
  double jitter_cm = 0.1;
  std::uint64_t seed = 1;
};

struct TrainedSegmenter {
  PointSegmenter model{nullptr};
  PointSegmenterInfo info;      // with the offsets fitted on the validation garments
  double validation_accuracy = 0;  // the share of validation points whose most probable class is right
};

// `training` and `validation` loaded with DataOptions::point_slots; `points`
// per cloud (the shape model's training_points). `progress` gets a line per
// epoch. Throws std::invalid_argument without samples or point classes.
TrainedSegmenter train_point_segmenter(const ShapeModel& shape, const ShapeModelInfo& info,
                                       const std::vector<TrainingSample>& training,
                                       const std::vector<TrainingSample>& validation, int points,
                                       const SegmenterTraining& options,
                                       const std::function<void(const std::string&)>& progress = {});

// The offset matrix of each class (fit_offset) over the samples' truth panels, with the
// segmenter's probabilities on the first `points` of each sample's cloud
// (what evaluation feeds it). Classes no sample has, or that hold fewer than
// kMinPointMass points, get none.
std::map<std::string, OffsetMatrix> fit_placement_offsets(const ShapeModel& shape, const ShapeModelInfo& info,
                                                             const PointSegmenter& segmenter,
                                                             const std::vector<TrainingSample>& samples, int points);

// The share of the first `points` of each sample's cloud whose most probable
// class is the one it lies on (points on no class are not counted).
double segmentation_accuracy(const ShapeModel& shape, const ShapeModelInfo& info, const PointSegmenter& segmenter,
                             const std::vector<TrainingSample>& samples, int points);

}  // namespace nt::nn
