// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a model folder's model.json, read as `run` and `eval`
// read it (architecture, sizes, panel classes, statistics, seams). The folder
// has no weights.pt, so a description that passes every check builds its
// network and is then refused for the missing weights.
#include "nn/model_file.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

std::filesystem::path scratch_folder() {
  std::string name = (std::filesystem::temp_directory_path() / "nt_fuzz_model_XXXXXX").string();
  if (!mkdtemp(name.data())) std::abort();
  return name;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path folder = scratch_folder();
  {
    std::ofstream out(folder / "model.json", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const std::string architecture = nt::nn::model_architecture(folder);
    if (architecture == "neuraltailor") nt::nn::load_neuraltailor(folder);
    if (architecture == "lstm_baseline") nt::nn::load_lstm_baseline(folder);
    if (architecture == "stitch_mlp") nt::nn::load_stitch_mlp(folder);
  } catch (const std::exception&) {
  }
  return 0;
}
