// SPDX-License-Identifier: BSD-3-Clause
#include "synth/design.hpp"

namespace nt::synth {

double Design::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw DesignError("design parameter '" + name + "' is not set");
  return it->second;
}

double sample_uniform(std::mt19937_64& rng, const ParamRange& range) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
  return range.min + unit * (range.max - range.min);
}

}  // namespace nt::synth
