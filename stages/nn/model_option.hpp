// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The trained model folder the nn stages share (shape/ and stitch/ inside, as
// `neuraltailor train` writes it), loaded once per process and folder.

#include "nn/model_file.hpp"
#include "nn/shape_model.hpp"
#include "pipeline/params.hpp"
#include "pipeline/stage.hpp"

#include <c10/util/Exception.h>

#include <filesystem>
#include <map>
#include <memory>
#include <vector>

namespace nt {

struct LoadedModels {
  nn::ShapeModel shape;
  nn::ShapeModelInfo shape_info;
  nn::StitchMlp stitch{nullptr};  // null when the folder has no stitch model
  nn::StitchModelInfo stitch_info;
  nn::PointSegmenter segmenter{nullptr};  // null when the folder has no segmentation/ (`neuraltailor segment`)
  nn::PointSegmenterInfo segmenter_info;
};

// Throws naming the folder and what is missing or wrong in it.
const LoadedModels& loaded_models(const std::filesystem::path& folder);

struct ModelOption {
  std::filesystem::path folder;
  void declare(Params& p) {
    p.add("model", &folder, std::filesystem::path(), "Trained model folder (with shape/ and stitch/)")
        .must_exist()
        .agree("model");
  }
  const LoadedModels& get() const;  // the pipeline names the stage in messages
};

// The batch's packets by cloud size, for clouds of one size to go through a
// network as one batch; empty when some packet has no points (the stage then
// runs them one by one, so that those fail alone).
std::map<size_t, std::vector<Packet*>> by_cloud_size(std::vector<Packet>& batch);

// Runs f; LibTorch's errors come out as a StageError with their message only
// (their what() carries a C++ backtrace of some 30 frames, of no use to a user).
template <class F>
decltype(auto) without_torch_trace(F&& f) {
  try {
    return f();
  } catch (const c10::Error& e) {
    throw StageError(e.what_without_backtrace());
  }
}

}  // namespace nt
