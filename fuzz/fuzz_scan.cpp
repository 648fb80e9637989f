// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the scan readers (PLY, OBJ, PCD, XYZ/TXT through PCL and
// our checks). The first byte picks the format; the rest is the file.
#include "scan/scan_io.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kExtensions[] = {".ply", ".obj", ".stl", ".pcd", ".xyz", ".txt"};
  if (size < 1) return 0;
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("nt_fuzz_scan_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::filesystem::path file = dir / (std::string("input") + kExtensions[data[0] % 6]);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    nt::read_scan(file);
  } catch (const std::runtime_error&) {
    // A clear error is the right answer to a bad file; crashes and hangs are not.
  }
  std::filesystem::remove(file);
  return 0;
}
