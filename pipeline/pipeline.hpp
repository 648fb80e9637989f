// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A chain of configured stages, built from YAML and checked before anything runs:
//
//   plugins: [../build/plugins]          # folders or .so files, relative to this file
//   inputs: {include: ["*.ply"], exclude: ["*_segmentation.txt"]}
//   pipeline:
//     - stage: io.load_scan
//     - stage: pcl.resample
//       with: {points: 2000}
//
// Overrides ("noise.gaussian.sigma=0.3", or "<id>.<option>=..." for a stage given
// an `id:`) are applied after the file, and reported at "--set" when wrong.

#include "pipeline/config_value.hpp"
#include "pipeline/params.hpp"
#include "pipeline/stage.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace nt {

struct StageSlot {
  std::string id;     // from `id:`, or the stage name
  std::string label;  // "pipeline[2] noise.gaussian" for messages
  SourceLocation where;
  std::unique_ptr<Stage> stage;
  std::unique_ptr<Params> params;
};

// Which files of an input folder are inputs (shell globs on the file name).
struct InputSelection {
  std::vector<std::string> include{"*.ply", "*.obj", "*.stl", "*.pcd", "*.xyz", "*.txt"};
  std::vector<std::string> exclude{"*_segmentation.txt"};
};

class Pipeline {
 public:
  // `extra_keys`: top-level keys a command reads itself (e.g. "dataset" for `synth`).
  static Pipeline load(const std::filesystem::path& config, const std::vector<std::string>& overrides = {},
                       const std::vector<std::string>& extra_keys = {});
  // `given`: what the packets carry before the first stage (None when a loader stage reads them).
  static Pipeline from_config(const ConfigValue& root, const std::vector<std::string>& overrides = {},
                              Data given = Data::None, const std::vector<std::string>& extra_keys = {});

  Pipeline(Pipeline&&) = default;
  Pipeline& operator=(Pipeline&&) = default;

  // Every stage in order on one packet. An exception names the stage that threw.
  void run(Packet& packet) const;
  // Stages [begin, end) in order on one packet (the first ones, then the rest).
  void run(Packet& packet, size_t begin, size_t end) const;
  // Every stage in order on a batch, each stage seeing the packets that have not
  // failed so far. Returns one error per packet ("stage: message"), empty for
  // those that went through.
  std::vector<std::string> run(std::vector<Packet>& batch) const;

  const std::vector<StageSlot>& stages() const { return stages_; }
  const InputSelection& inputs() const { return inputs_; }
  const std::string& file() const { return file_; }

 private:
  Pipeline() = default;
  void check_chain(Data given) const;
  void check_agreements() const;  // options with one agreement key hold one value
  std::vector<StageSlot> stages_;
  InputSelection inputs_;
  std::string file_;
};

// Split "stage.name.option=value" into target ("stage.name"), option and value.
struct Override {
  std::string target, option, value;
};
Override parse_override(const std::string& text);

}  // namespace nt
