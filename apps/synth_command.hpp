// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>
#include <vector>

namespace nt {

struct SynthArgs {
  std::string config, output;
  int shard_index = 0, shard_count = 1;
  std::vector<std::string> overrides;
  int threads = 1, per_type = -1;
  bool overwrite = false, quiet = false;
};

// `neuraltailor synth`: a dataset of synthetic garments in the original layout.
int synth_command(const SynthArgs& args);

}  // namespace nt
