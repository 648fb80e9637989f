#pragma once
// The trained model folder the nn stages share (shape/ and stitch/ inside, as
// `neuraltailor train` writes it), loaded once per process and folder.

#include "nn/model_file.hpp"
#include "nn/shape_model.hpp"
#include "pipeline/params.hpp"

#include <filesystem>
#include <memory>

namespace nt {

struct LoadedModels {
  nn::ShapeModel shape;
  nn::ShapeModelInfo shape_info;
  nn::StitchMlp stitch{nullptr};  // null when the folder has no stitch model
  nn::StitchModelInfo stitch_info;
};

// Throws naming the folder and what is missing or wrong in it.
const LoadedModels& loaded_models(const std::filesystem::path& folder);

struct ModelOption {
  std::filesystem::path folder;
  void declare(Params& p) {
    p.add("model", &folder, std::filesystem::path(), "Trained model folder (with shape/ and stitch/)").must_exist();
  }
  const LoadedModels& get() const;  // the pipeline names the stage in messages
};

}  // namespace nt
