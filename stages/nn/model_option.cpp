// SPDX-License-Identifier: BSD-3-Clause
#include "stages/nn/model_option.hpp"

#include "nn/threads.hpp"
#include "pipeline/stage.hpp"

#include "garment/process_cache.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace nt {

const LoadedModels& loaded_models(const std::filesystem::path& folder) {
  static ProcessCache<LoadedModels> cache;
  return cache.get(folder, [&] {
    const auto shape_dir = folder / "shape";
    if (!std::filesystem::is_directory(shape_dir))
      throw std::runtime_error(folder.string() +
                               ": not a model folder (no shape/ inside; `neuraltailor train` makes one)");
    auto m = std::make_unique<LoadedModels>();
    m->shape = nn::ShapeModel::load(shape_dir, &m->shape_info);
    m->shape.module().eval();
    if (std::filesystem::is_directory(folder / "stitch")) {
      nn::LoadedStitchMlp s = nn::load_stitch_mlp(folder / "stitch");
      m->stitch = s.model;
      m->stitch_info = s.info;
      m->stitch->eval();
    }
    if (std::filesystem::is_directory(folder / "segmentation")) {
      nn::LoadedPointSegmenter s = nn::load_point_segmenter(folder / "segmentation");
      std::vector<std::string> names;
      for (int p = 0; p < m->shape_info.classes.size(); ++p) names.push_back(m->shape_info.classes.name(p));
      if (s.info.classes != names || s.model->options().features != m->shape.point_feature_size())
        throw std::runtime_error((folder / "segmentation").string() +
                                 ": the point segmenter was trained for another shape model (its panel classes or "
                                 "point features differ from shape/'s); train it again with `neuraltailor segment " +
                                 folder.string() + " --input DATASET`");
      m->segmenter = s.model;
      m->segmenter_info = s.info;
      m->segmenter->eval();
    }
    return m;
  });
}

std::map<size_t, std::vector<Packet*>> by_cloud_size(std::vector<Packet>& batch) {
  std::map<size_t, std::vector<Packet*>> groups;
  for (auto& p : batch) {
    if (!p.cloud || p.cloud->empty()) return {};
    groups[p.cloud->size()].push_back(&p);
  }
  return groups;
}

const LoadedModels& ModelOption::get() const {
  if (folder.empty()) throw StageError("option 'model' is required: a trained model folder");
  return loaded_models(folder);
}

}  // namespace nt
