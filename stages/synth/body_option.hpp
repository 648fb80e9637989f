// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The body options that synth stages share, and the body they name.

#include "pipeline/params.hpp"
#include "synth/body_model.hpp"

namespace nt {

struct BodyOption {
  std::filesystem::path file, cache;
  void declare(Params& p) {
    p.add("body", &file, std::filesystem::path(), "Body mesh (default: the MakeHuman body of assimp-testmodels)")
        .must_exist();
    p.add("cache", &cache, std::filesystem::path(),
          "Folder that keeps the body's distance field between runs (none: rebuild)");
  }
  const synth::BodyModel& model() const { return synth::body_model(file, cache); }
};

}  // namespace nt
