// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A model on disk is a folder: `weights.pt` (LibTorch archive of the module's
// parameters) and `model.json` (architecture name and sizes, the panel class
// list, the standardization statistics, and free-form training notes).
//
//   nt::nn::save_model("models/mine", model, {classes, stats});
//   nt::nn::LoadedNeuralTailor loaded = nt::nn::load_neuraltailor("models/mine");
//   loaded.model->eval();

#include "garment/panel_classes.hpp"
#include "nn/models.hpp"
#include "nn/options.hpp"
#include "nn/standardization.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace nt::nn {

// What the shape model's outputs mean: version 2 (the only one read) has straight
// edges as control point (0.5, 0), presence and row logits, and placements
// relative to the input cloud's centroid (the frame pcl.align's center: xyz makes).
constexpr int kShapeRepresentation = 2;

struct ShapeModelInfo {
  PanelClasses classes = PanelClasses::defaults();
  Standardization stats{};
  PresenceGroups presence_groups{};
  std::string training_json = "{}";  // a JSON object: recipe, data, time
};

// Min-max statistics of the 16 pair features of the stitch model, and the
// probability above which a pair is stitched (tuned on validation patterns).
// A kind of seam: the panel class, edge index and the panel's edge count on
// each side (the smaller side first).
struct SeamKind {
  std::string class_a;
  int edge_a = 0, edges_a = 0;
  std::string class_b;
  int edge_b = 0, edges_b = 0;
  bool operator<(const SeamKind& o) const {
    return std::tie(class_a, edge_a, edges_a, class_b, edge_b, edges_b) <
           std::tie(o.class_a, o.edge_a, o.edges_a, o.class_b, o.edge_b, o.edges_b);
  }
  bool operator==(const SeamKind& o) const { return !(*this < o) && !(o < *this); }
};

struct StitchModelInfo {
  std::vector<double> feature_min = std::vector<double>(16, 0.0);
  std::vector<double> feature_range = std::vector<double>(16, 1.0);
  double threshold = 0.5;
  // The kinds of seam the training garments have (model.json "seams"); two
  // panel shapes they sew together are sewn only by these (stitch_model.hpp).
  std::set<SeamKind> seams;
  // Per set of panel classes a training garment has (sorted names), the kinds
  // of seam of those garments (model.json "garment_seams"): a pattern with
  // exactly such a set is sewn by these alone (stitch_model.hpp).
  std::map<std::vector<std::string>, std::set<SeamKind>> garment_seams;
  std::string training_json = "{}";
};

// A point segmenter (nn/point_placement.hpp) beside a shape model: the panel
// class names of its logits (the shape model's, in order), and per class where
// its panels sit from the points it holds: the offset, cm, in the panel's own
// frame, is M [width, height, sx, sy, sz, 1], of the panel's 2D bounding box
// and the spread (standard deviation per axis) of the class's points
// (model.json "offsets": M's 18 numbers row by row).
using OffsetMatrix = Eigen::Matrix<double, 3, 6>;
struct PointSegmenterInfo {
  std::vector<std::string> classes;
  std::map<std::string, OffsetMatrix> offsets;
  std::string training_json = "{}";
};

// Writes (atomically, file by file) the folder, creating it. Throws nt::FileError.
// The model's panel count must equal info.classes.size().
void save_model(const std::filesystem::path& folder, NeuralTailor& model, const ShapeModelInfo& info);
void save_model(const std::filesystem::path& folder, LstmBaseline& model, const ShapeModelInfo& info);
void save_model(const std::filesystem::path& folder, StitchMlp& model, const StitchModelInfo& info);
void save_model(const std::filesystem::path& folder, PointSegmenter& model, const PointSegmenterInfo& info);

// "neuraltailor", "lstm_baseline" or "stitch_mlp"; throws nt::FileError /
// std::runtime_error (naming the file and key) for a missing or malformed model.json.
std::string model_architecture(const std::filesystem::path& folder);

struct LoadedNeuralTailor {
  NeuralTailor model{nullptr};
  ShapeModelInfo info;
};
struct LoadedLstmBaseline {
  LstmBaseline model{nullptr};
  ShapeModelInfo info;
};
struct LoadedStitchMlp {
  StitchMlp model{nullptr};
  StitchModelInfo info;
};
struct LoadedPointSegmenter {
  PointSegmenter model{nullptr};
  PointSegmenterInfo info;
};

// Each throws when the folder holds another architecture, naming both.
LoadedNeuralTailor load_neuraltailor(const std::filesystem::path& folder);
LoadedLstmBaseline load_lstm_baseline(const std::filesystem::path& folder);
LoadedStitchMlp load_stitch_mlp(const std::filesystem::path& folder);
LoadedPointSegmenter load_point_segmenter(const std::filesystem::path& folder);

}  // namespace nt::nn
