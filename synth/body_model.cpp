// SPDX-License-Identifier: BSD-3-Clause
#include "synth/body_model.hpp"

#include "garment/process_cache.hpp"

#include <memory>

namespace nt::synth {

const BodyModel& body_model(const std::filesystem::path& file, const std::filesystem::path& cache_dir) {
  static ProcessCache<BodyModel> loaded;
  const std::filesystem::path path = file.empty() ? default_body_model() : file;
  return loaded.get(path, [&] {
    auto model = std::make_unique<BodyModel>();
    model->body = load_body(path);
    model->mesh.vertices = model->body.vertices.cast<float>();
    model->mesh.faces = model->body.faces;
    model->landmarks = measure_landmarks(model->body);
    model->field = cache_dir.empty() ? DistanceField::build(model->body.vertices, model->body.faces)
                                     : DistanceField::build_cached(model->body.vertices, model->body.faces, cache_dir);
    return model;
  });
}

}  // namespace nt::synth
