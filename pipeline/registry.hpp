// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The stages known to this process: the built-in ones, registered by static
// initialisers, and those of plugins loaded with load_plugin().

#include "pipeline/stage.hpp"

#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace nt {

struct StageInfo {
  std::string name;
  std::string description;
  std::string origin;  // "built-in" or the plugin file
  StageFactory factory;
};

class Registry {
 public:
  static Registry& instance();

  void add(StageInfo info);
  const StageInfo* find(const std::string& name) const;
  std::vector<std::string> names() const;     // sorted
  std::vector<const StageInfo*> all() const;  // sorted by name

  // A new stage with its options declared (defaults set) and its name recorded.
  std::unique_ptr<Stage> create(const std::string& name, Params& params) const;

  // Load a plugin file (dlopen) and check its ABI; throws PluginError naming the
  // file and the reason. Loading the same file twice is a no-op.
  void load_plugin(const std::filesystem::path& file);
  // Every plugin in a folder (libneuraltailor_stage_*.so) or a single file.
  void load_plugins(const std::filesystem::path& folder_or_file);
  // The folders and files of NEURALTAILOR_PLUGIN_PATH (':'-separated).
  void load_plugins_from_environment();

 private:
  Registry() = default;
  std::map<std::string, StageInfo> stages_;
  std::vector<std::string> loaded_plugins_;
  std::string loading_;               // plugin being loaded, "" = built-in
  std::vector<std::string> clashes_;  // names registered twice during the current load
  mutable std::recursive_mutex mutex_;
};

}  // namespace nt
