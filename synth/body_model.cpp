#include "synth/body_model.hpp"

#include <map>
#include <memory>
#include <mutex>

namespace nt::synth {

const BodyModel& body_model(const std::filesystem::path& file, const std::filesystem::path& cache_dir) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<BodyModel>> loaded;
  const std::filesystem::path path = file.empty() ? default_body_model() : file;
  std::lock_guard lock(mutex);
  auto& slot = loaded[std::filesystem::absolute(path).lexically_normal().string()];
  if (slot) return *slot;
  auto model = std::make_unique<BodyModel>();
  model->body = load_body(path);
  model->mesh.vertices = model->body.vertices.cast<float>();
  model->mesh.faces = model->body.faces;
  model->landmarks = measure_landmarks(model->body);
  model->field = cache_dir.empty() ? DistanceField::build(model->body.vertices, model->body.faces)
                                   : DistanceField::build_cached(model->body.vertices, model->body.faces, cache_dir);
  slot = std::move(model);
  return *slot;
}

}  // namespace nt::synth
