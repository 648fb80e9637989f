// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A garment design: the values of its parameters, by "component.parameter"
// name, in cm (or plain ratios where a name says so). A garment type (garment_type.hpp)
// samples one; the components (component.hpp) read theirs from it.
//
//   nt::synth::Design design;
//   design.set("skirt.length_cm", 55);
//   double length = design.at("skirt.length_cm");

#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

namespace nt::synth {

// A design that cannot be built: a missing parameter, a bad option, a
// component that needs a partner it lacks. The message names the component.
class DesignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParamRange {
  double min = 0;
  double max = 0;  // min == max: a fixed value
};

class Design {
 public:
  void set(const std::string& name, double value) { values_[name] = value; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  // DesignError naming the parameter when it is not set.
  double at(const std::string& name) const;
  const std::map<std::string, double>& values() const { return values_; }

 private:
  std::map<std::string, double> values_;
};

// Uniform in [range.min, range.max] from the top 53 bits of one draw: unlike
// std::uniform_real_distribution, the same on every standard library, so that a
// seed names the same garment everywhere.
double sample_uniform(std::mt19937_64& rng, const ParamRange& range);

}  // namespace nt::synth
