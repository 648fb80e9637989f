// SPDX-License-Identifier: BSD-3-Clause
#include "garment/dataset.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>

namespace fs = std::filesystem;

namespace nt {
namespace {

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError(file.string() + ": cannot read the file (does it exist?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw PatternError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

void collect_names(const nlohmann::json& lists, std::vector<std::string>& out) {
  if (!lists.is_object()) return;
  for (const auto& [reason, names] : lists.items())
    if (names.is_array())
      for (const auto& n : names)
        if (n.is_string()) out.push_back(n.get<std::string>());
}

}  // namespace

std::string garment_type_of_folder(const std::string& folder_name) {
  const auto us = folder_name.rfind('_');
  if (us == std::string::npos || us + 1 == folder_name.size()) return folder_name;
  const std::string tail = folder_name.substr(us + 1);
  const bool digits = std::all_of(tail.begin(), tail.end(), [](unsigned char c) { return std::isdigit(c); });
  // "skirt_2_panels" keeps its "_2" because "panels" follows it.
  return digits ? folder_name.substr(0, us) : folder_name;
}

std::vector<std::string> failed_samples(const fs::path& properties_file) {
  const nlohmann::json p = read_json(properties_file);
  std::vector<std::string> out;
  if (p.contains("failed") && p["failed"].is_array())
    for (const auto& n : p["failed"])
      if (n.is_string()) out.push_back(n.get<std::string>());
  for (const char* stage : {"sim", "render"})
    if (p.contains(stage) && p[stage].contains("stats") && p[stage]["stats"].contains("fails"))
      collect_names(p[stage]["stats"]["fails"], out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<DatasetSample> list_dataset(const fs::path& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw FileError(root.string() + ": not a dataset folder (does it exist?)");
  std::vector<DatasetSample> out;
  std::vector<fs::path> type_folders;
  for (const auto& e : fs::directory_iterator(root, ec))
    if (e.is_directory()) type_folders.push_back(e.path());
  if (ec) throw FileError(root.string() + ": cannot read the folder: " + ec.message());
  std::sort(type_folders.begin(), type_folders.end());
  for (const auto& tf : type_folders) {
    std::vector<std::string> failed;
    if (fs::exists(tf / "dataset_properties.json")) failed = failed_samples(tf / "dataset_properties.json");
    std::vector<fs::path> samples;
    for (const auto& e : fs::directory_iterator(tf, ec))
      if (e.is_directory() && fs::exists(e.path() / "specification.json")) samples.push_back(e.path());
    std::sort(samples.begin(), samples.end());
    const std::string type = garment_type_of_folder(tf.filename().string());
    for (const auto& s : samples) {
      const std::string name = s.filename().string();
      if (std::binary_search(failed.begin(), failed.end(), name)) continue;
      out.push_back(DatasetSample{type, tf.filename().string() + "/" + name, s});
    }
  }
  return out;
}

DatasetSplit read_split(const fs::path& file) {
  const nlohmann::json j = read_json(file);
  if (!j.is_object())
    throw PatternError(file.string() + ": expected an object with train/validation/test/unseen lists");
  DatasetSplit split;
  auto take = [&](const char* key, std::vector<std::string>& into) {
    if (!j.contains(key)) return;
    if (!j[key].is_array()) throw PatternError(file.string() + ": \"" + key + "\" must be a list of sample ids");
    for (const auto& v : j[key]) {
      if (!v.is_string()) throw PatternError(file.string() + ": \"" + key + "\" holds a value that is not a string");
      into.push_back(v.get<std::string>());
    }
  };
  take("train", split.train);
  take("validation", split.validation);
  take("test", split.test);
  take("unseen", split.unseen);
  return split;
}

void write_split(const DatasetSplit& split, const fs::path& file) {
  nlohmann::ordered_json j;
  j["train"] = split.train;
  j["validation"] = split.validation;
  j["test"] = split.test;
  j["unseen"] = split.unseen;
  write_file_atomic(file, j.dump(1) + "\n");
}

}  // namespace nt
