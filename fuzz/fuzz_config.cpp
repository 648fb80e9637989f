// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: pipeline YAML (the reader's alias and depth limits, then
// the pipeline built from it: stages, options, the chain).
#include "pipeline/config.hpp"
#include "pipeline/errors.hpp"
#include "pipeline/pipeline.hpp"
#include "stages/builtin.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nt::link_builtin_stages();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nt::ConfigValue root = nt::parse_yaml(text, "fuzz.yaml", "/nonexistent");
    nt::Pipeline::from_config(root, {});
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
