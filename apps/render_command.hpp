// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>
#include <vector>

namespace nt {

// `neuraltailor render SAMPLE... --output DIR`: front and back pictures of
// dataset samples (the draped garment over the body, coloured by panel), and a
// contact sheet of all of them.
int render_command(const std::vector<std::string>& samples, const std::string& output, int size);

}  // namespace nt
