#pragma once
// Training samples read from a dataset in the NeuralTailor layout
// (garment/dataset.hpp): each sample's pattern as tensors and its point cloud,
// sampled once by area from the garment mesh and cached on disk, and batches
// balanced across garment types.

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
  std::string id;    // "<type>_<N>/<sample>"
  std::string type;  // garment type
  Pattern truth;
  PatternTensors tensors;
  torch::Tensor points;  // [N, 3] float32, cm
};

struct DataOptions {
  std::filesystem::path root;       // the dataset folder (with split.json)
  std::string input = "sim";        // "sim": the draped mesh; "scan_imitation": its scanner-visible part
  int points = 2000;
  std::filesystem::path cache_dir;  // where sampled clouds are kept (default: <root>/.point_cache)
  PanelClasses classes = PanelClasses::defaults();
  int64_t max_edges = 14;
  bool progress = true;             // a line now and then while reading
};

// The samples named by `ids` (entries of split.json). Samples whose files are
// missing are skipped with a warning on stderr; a pattern that does not fit the
// class list (unknown class, more edges than max_edges) is an error naming it.
std::vector<TrainingSample> load_samples(const DataOptions& options, const std::vector<std::string>& ids);

DatasetSplit read_dataset_split(const std::filesystem::path& root);  // <root>/split.json, with a clear error

// Batches of about `batch` samples in which every garment type appears as
// evenly as the counts allow (types interleaved after a per-type shuffle).
std::vector<std::vector<int>> balanced_batches(const std::vector<TrainingSample>& samples, int batch,
                                               std::mt19937_64& rng);

// Standardized points of the chosen samples, [B, N, 3].
torch::Tensor batch_points(const std::vector<TrainingSample>& samples, const std::vector<int>& indices,
                           const Standardization& stats);

std::vector<PatternTensors> batch_tensors(const std::vector<TrainingSample>& samples, const std::vector<int>& indices);

}  // namespace nt::nn
