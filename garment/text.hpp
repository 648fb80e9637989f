// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Lists in messages: "a, b, c".

#include <string>

namespace nt {

// The items (anything a std::string can be added to: strings, C strings) with
// `sep` between them.
template <class Range>
std::string join(const Range& items, const std::string& sep = ", ") {
  std::string out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += sep;
    out += item;
    first = false;
  }
  return out;
}

}  // namespace nt
