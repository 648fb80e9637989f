// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a synthetic dataset holds: per garment type, how many samples go to
// which split, their folder and names, and the seed each is designed with.
// The same plan gives the same samples, whichever shard or run makes them.

#include "synth/garment_type.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace nt::synth {

struct DatasetPlan {
  std::uint64_t seed = 1;
  std::filesystem::path types_dir;
  int train = 400, validation = 100, test = 100;  // per seen type
  int unseen = 150;                               // per unseen type
};

struct TypePlan {
  std::string type, split;  // split: "seen" or "unseen", as the type file says
  std::string folder;       // "<type>_<count>"
  int train = 0, validation = 0, test = 0, count = 0;
  std::string sample_name(int index) const;  // "<type>_00042"
  std::string sample_id(int index) const;    // "<folder>/<name>"
  // "train", "validation", "test" or "unseen": samples are split in index order.
  std::string split_of(int index) const;
};

// Every type's part of the plan. `per_type` >= 0 makes that many samples of
// every type instead, a seen type's split in the plan's proportions.
std::vector<TypePlan> plan_types(const DatasetPlan& plan, const std::vector<GarmentType>& types, int per_type = -1);

// The design seed of a type's index-th sample (a hash of the three).
std::uint64_t sample_seed(std::uint64_t dataset_seed, const std::string& type, int index);

}  // namespace nt::synth
