// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The dataset layout of NeuralTailor's garments, which the project's generator
// writes and which the original dataset uses too:
//
//   <root>/<type>_<N>/dataset_properties.json        generation settings, failed samples
//   <root>/<type>_<N>/<sample>/specification.json    the sewing pattern
//   <root>/<type>_<N>/<sample>/<sample>_sim.obj      the draped garment
//   <root>/<type>_<N>/<sample>/<sample>_sim_segmentation.txt        a panel name per vertex
//   <root>/<type>_<N>/<sample>/<sample>_scan_imitation.obj (+ _segmentation.txt)
//   <root>/<type>_<N>/<sample>/<sample>_pattern.svg
//   <root>/split.json   {"train": [...], "validation": [...], "test": [...], "unseen": [...]}
//                       entries are "<type>_<N>/<sample>"

#include <filesystem>
#include <string>
#include <vector>

namespace nt {

struct DatasetSample {
  std::string type;              // garment type, e.g. "skirt_2_panels"
  std::string id;                // "<type>_<N>/<sample>", as the split file names it
  std::filesystem::path folder;  // <root>/<type>_<N>/<sample>

  std::string name() const { return folder.filename().string(); }
  std::filesystem::path specification() const { return folder / "specification.json"; }
  std::filesystem::path sim_mesh() const { return folder / (name() + "_sim.obj"); }
  std::filesystem::path sim_segmentation() const { return folder / (name() + "_sim_segmentation.txt"); }
  std::filesystem::path scan_mesh() const { return folder / (name() + "_scan_imitation.obj"); }
  std::filesystem::path scan_segmentation() const { return folder / (name() + "_scan_imitation_segmentation.txt"); }
  std::filesystem::path svg() const { return folder / (name() + "_pattern.svg"); }
};

// The garment type of a type folder name: "tee_2300" -> "tee", "skirt_2_panels_150" -> "skirt_2_panels".
std::string garment_type_of_folder(const std::string& folder_name);

// Names of the samples dataset_properties.json lists as failed: our "failed" list,
// and the original dataset's lists under sim.stats.fails (and render.stats.fails).
std::vector<std::string> failed_samples(const std::filesystem::path& properties_file);

// Every usable sample under `root` (type folders holding dataset_properties.json or
// sample folders), sorted; failed samples and folders without specification.json
// are left out. Throws FileError naming a root that cannot be read.
std::vector<DatasetSample> list_dataset(const std::filesystem::path& root);

struct DatasetSplit {
  std::vector<std::string> train, validation, test, unseen;
};
DatasetSplit read_split(const std::filesystem::path& file);                      // errors name file and key
void write_split(const DatasetSplit& split, const std::filesystem::path& file);  // atomic

}  // namespace nt
