// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Training samples read from a dataset in the NeuralTailor layout
// (garment/dataset.hpp): each sample's pattern as tensors and a dense point
// cloud, sampled once by area from the garment mesh and cached on disk, from
// which every epoch draws a fresh subset (with a small jitter); and batches
// balanced across garment types.
//
// The networks' frame: each garment is centred on its mesh's area centroid, the
// points and the universal translations alike, so that what the model sees does
// not depend on where a scanner put its origin (pcl.align's center: xyz does the
// same to an input at inference).

#include "garment/dataset.hpp"
#include "garment/panel_classes.hpp"
#include "garment/pattern.hpp"
#include "nn/pattern_tensor.hpp"
#include "nn/standardization.hpp"

#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace nt::nn {

struct TrainingSample {
  std::string id;              // "<type>_<N>/<sample>"
  std::string type;            // garment type
  Pattern truth;               // as in the dataset (the body's frame)
  PatternTensors tensors;      // universal translations relative to `centroid`
  torch::Tensor points;        // [dense, 3] float32, cm, relative to `centroid`
  Eigen::Vector3d centroid;    // the mesh's area centroid, in the body's frame
  std::filesystem::path mesh;  // the mesh the points come from (empty for an outfit of two or a part)
  // With DataOptions::point_slots: the panel class slot each cached point lies
  // on (int64 [dense]; -1 where the mesh's segmentation names no class), the
  // mesh's area on each slot (float64 [P], cm^2) and its first moment (area x
  // area centroid, body frame, float64 [P, 3]), and the mesh's whole area.
  torch::Tensor point_slots, slot_area, slot_moment;
  double area = 0;
};

struct DataOptions {
  std::filesystem::path root;       // the dataset folder (with split.json)
  std::string input = "sim";        // "sim": the draped mesh; "scan_imitation": its scanner-visible part
  int points = 2000;                // points the network sees
  int dense_points = 0;             // points cached per garment to draw from (0: 8 * points)
  std::filesystem::path cache_dir;  // where sampled clouds are kept (default: <root>/.point_cache)
  PanelClasses classes = PanelClasses::defaults();
  int64_t max_edges = 14;
  bool progress = true;  // a line now and then while reading
  // Also read where each cached point lies: the sim mesh's per-vertex
  // segmentation (`_sim_segmentation.txt`), a face taking the label most of its
  // corners have. For part_samples; only with input "sim".
  bool point_slots = false;
};

// The samples named by `ids` (entries of split.json). Samples whose files are
// missing are skipped with a warning on stderr; a pattern that does not fit the
// class list (unknown class, more edges than max_edges) is an error naming it.
std::vector<TrainingSample> load_samples(const DataOptions& options, const std::vector<std::string>& ids);

DatasetSplit read_dataset_split(const std::filesystem::path& root);  // <root>/split.json, with a clear error

// Outfits: two training garments worn together, so that the model also sees
// panel classes side by side that no single garment type has (sleeves with
// trousers, a top over a skirt), as scans of people in more than one garment
// have them. A pair is two types with no panel class in common, one worn above
// the other (its mesh's top and bottom both at least `above_cm` higher, by the
// types' medians). Each outfit takes a random such pair of types, then a random
// garment of each; its pattern is both patterns, its cloud both dense clouds
// mixed in proportion to their pattern areas (in random order, so every prefix
// is a uniform sample), centred on the pair's area centroid. Its type is
// "outfit:<upper>+<lower>". `samples` may hold parts (part_samples), each
// kind of part a type of its own: a bodice without its trousers over waistband
// trousers is then worn as a waistband jumpsuit is; the pair's cloud has as
// many points as the smaller of the two. None when no pair of types qualifies.
std::vector<TrainingSample> outfit_samples(const std::vector<TrainingSample>& samples, int count,
                                           const DataOptions& options, std::uint64_t seed, double above_cm = 10);

// fit_presence_groups (nn/pattern_tensor.hpp) over the samples' patterns.
PresenceGroups fit_presence_groups(const std::vector<TrainingSample>& samples);

// Parts: training garments with one of their components taken away (its
// points and its panels, and the seams to them), so that the model learns that
// a component is there when its points are, not because the rest of the
// garment usually comes with it (a jacket without its sleeves, a waistband
// dress without its top). A component is a presence group of two or more
// slots (`groups`, as fit_presence_groups finds them: the panels that come and
// go together, such as a pair of sleeves or a hood); it may go when the panels
// left are one piece by the garment's seams and cover at least `min_kept` of
// its mesh's area. Each part takes a random kind (garment type and component),
// then a random garment of it; its cloud is the dense points not on the
// component, in their order, centred on the area centroid of the mesh left.
// Its type is "part:<type>-<first class of the component>". Needs samples
// loaded with DataOptions::point_slots; none when no garment has a component
// that may go.
std::vector<TrainingSample> part_samples(const std::vector<TrainingSample>& samples, int count,
                                         const PresenceGroups& groups, const DataOptions& options,
                                         std::uint64_t seed, double min_kept = 0.5);

// Batches of about `batch` samples in which every garment type appears as
// evenly as the counts allow (types interleaved after a per-type shuffle).
std::vector<std::vector<int>> balanced_batches(const std::vector<TrainingSample>& samples, int batch,
                                               std::mt19937_64& rng);

// How the points of a training batch are drawn: `points` of each garment's dense
// cloud, a fresh random subset each time, with Gaussian jitter of sigma jitter_cm.
struct PointDraw {
  int points = 2000;
  double jitter_cm = 0.1;
  std::mt19937_64* rng = nullptr;  // null: the first `points` of the cloud, no jitter (validation, evaluation)
};

// Standardized points of the chosen samples, [B, points, 3]. With `slots`
// (samples loaded with DataOptions::point_slots): the class slot each drawn
// point lies on, [B, points] int64.
torch::Tensor batch_points(const std::vector<TrainingSample>& samples, const std::vector<int>& indices,
                           const Standardization& stats, const PointDraw& draw, torch::Tensor* slots = nullptr);
// The first `points` of a sample's cloud (cm, centred): what evaluation feeds the model.
torch::Tensor fixed_points(const TrainingSample& sample, int points);

std::vector<PatternTensors> batch_tensors(const std::vector<TrainingSample>& samples, const std::vector<int>& indices);

}  // namespace nt::nn
