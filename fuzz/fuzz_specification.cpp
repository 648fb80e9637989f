// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: specification.json (parse and validate a sewing pattern),
// and writing back what was read.
#include "garment/specification.hpp"
#include "garment/validate.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nt::Pattern p = nt::parse_specification(text, "fuzz.json");
    // What was read is written and read again to the same pattern.
    const nt::Pattern again = nt::parse_specification(nt::format_specification(p), "again.json");
    if (again != p) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
