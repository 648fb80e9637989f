// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where a stage writes a packet's file, with a clear error when there is nowhere to write.

#include "pipeline/packet.hpp"

#include <stdexcept>

namespace nt {

inline std::filesystem::path output_file(const Packet& packet, const std::string& name) {
  if (packet.output_dir.empty())
    throw std::runtime_error("no output folder for " + packet.id + " (run the pipeline with --output)");
  return packet.output_dir / name;
}

}  // namespace nt
