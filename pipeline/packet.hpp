// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One garment travelling through the pipeline. Plain data only: stages that
// need PCL include it themselves; the cloud is held through a forward declaration
// so that this header stays cheap to include.

#include "garment/mesh_io.hpp"
#include "garment/pattern.hpp"
#include "scan/cloud.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nt {

// What a garment is made from in `neuraltailor synth`: a garment type and the
// seed its design parameters are sampled with.
struct Design {
  std::string type;
  std::uint64_t seed = 0;
};

// A warning about an input, with the stage that gave it (its registered name).
struct Warning {
  std::string stage;
  std::string text;
};

struct Packet {
  std::string id;                    // unique within a run: the input path relative to the input root
  std::filesystem::path source;      // the input file
  std::filesystem::path output_dir;  // where stages write this packet's files (a staging folder during a run)
  // Free-form, stages may add. A key "note.NAME" is also said on the input's
  // progress line when it finishes ("ok a.obj (1.0 s): refit: sewn, 0.9 cm ...").
  std::map<std::string, std::string> metadata;
  std::vector<Warning> warnings;                // reported with the packet's result
  std::optional<Design> design;                 // Data::Design

  // Data::Alignment: the motion pcl.align applied, from the input's frame and
  // units to the networks' (cm); several aligning stages compose into one.
  std::optional<Eigen::Matrix4d> to_training;

  std::optional<Mesh> mesh;
  std::shared_ptr<Cloud> cloud;   // cm
  std::vector<int> cloud_labels;  // optional, index mesh->label_names or truth panels

  std::optional<Pattern> truth;
  Eigen::MatrixXf codes;      // panel classes x code size
  Eigen::MatrixXf attention;  // points x panel classes
  std::optional<Pattern> pattern;
  std::vector<std::string> open_loops;  // predicted panels whose loop did not close (a closing edge was added)
  std::map<std::string, double> metrics;

  // A seed for a stage's random numbers on this packet: the same for the same
  // stage seed and packet id whatever the thread or order in which packets run.
  std::uint64_t seed_for(std::uint64_t stage_seed) const;
};

}  // namespace nt
