// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scan-imitation options that noise.scan_imitation and synth.write_sample
// share: one declaration, one help text, one check.

#include "pipeline/params.hpp"
#include "pipeline/stage.hpp"
#include "synth/scan_imitation.hpp"

#include <string>

namespace nt {

struct ScanImitationOption {
  synth::ScanImitationOptions options;  // the seed is the packet's
  void declare(Params& p) {
    const synth::ScanImitationOptions defaults;
    p.add("rays", &options.rays, defaults.rays, "Scan imitation: rays cast from each face centre in random directions")
        .min(1);
    p.add("min_visible", &options.min_visible, defaults.min_visible,
          "Scan imitation: a face stays when at least this many of its rays reach the camera box")
        .min(1);
  }
  void check() const {
    if (options.min_visible > options.rays)
      throw StageError("min_visible (" + std::to_string(options.min_visible) + ") exceeds rays (" +
                       std::to_string(options.rays) + ")");
  }
};

}  // namespace nt
