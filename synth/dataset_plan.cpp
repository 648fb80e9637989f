// SPDX-License-Identifier: BSD-3-Clause
#include "synth/dataset_plan.hpp"

#include <algorithm>
#include <cstdio>

namespace nt::synth {

std::string TypePlan::sample_name(int index) const {
  char name[256];
  std::snprintf(name, sizeof name, "%s_%05d", type.c_str(), index);
  return name;
}

std::string TypePlan::sample_id(int index) const { return folder + "/" + sample_name(index); }

std::string TypePlan::split_of(int index) const {
  if (split == "unseen") return "unseen";
  return index < train ? "train" : index < train + validation ? "validation" : "test";
}

std::vector<TypePlan> plan_types(const DatasetPlan& plan, const std::vector<GarmentType>& types, int per_type) {
  std::vector<TypePlan> out;
  for (const auto& t : types) {
    TypePlan p;
    p.type = t.name;
    p.split = t.split;
    if (t.split == "seen") {
      if (per_type >= 0) {  // keep the configured proportions
        const double total = std::max(1, plan.train + plan.validation + plan.test);
        p.validation = int(per_type * plan.validation / total);
        p.test = int(per_type * plan.test / total);
        p.train = per_type - p.validation - p.test;
      } else {
        p.train = plan.train, p.validation = plan.validation, p.test = plan.test;
      }
      p.count = p.train + p.validation + p.test;
    } else {
      p.count = per_type >= 0 ? per_type : plan.unseen;
    }
    p.folder = t.name + "_" + std::to_string(p.count);
    out.push_back(p);
  }
  return out;
}

std::uint64_t sample_seed(std::uint64_t dataset_seed, const std::string& type, int index) {
  std::uint64_t h = 1469598103934665603ull ^ dataset_seed;
  for (unsigned char c : type) h = (h ^ c) * 1099511628211ull;
  return (h ^ std::uint64_t(index)) * 0x9E3779B97F4A7C15ull >> 1;  // keep it positive when printed as signed
}

}  // namespace nt::synth
