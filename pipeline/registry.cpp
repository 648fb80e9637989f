// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/registry.hpp"
#include "garment/text.hpp"

#include "pipeline/errors.hpp"
#include "pipeline/plugin_abi.hpp"
#include "pipeline/version.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <new>
#include <cstdlib>
#include <sstream>

namespace nt {

std::string error_text(const std::exception& e) {
  return dynamic_cast<const std::bad_alloc*>(&e) ? "ran out of memory" : e.what();
}

void Stage::run(std::vector<Packet>& batch) const {
  std::vector<std::string> errors(batch.size());
  bool failed = false;
  for (size_t i = 0; i < batch.size(); ++i) {
    try {
      run(batch[i]);
    } catch (const std::exception& e) {
      errors[i] = error_text(e);
      failed = true;
    }
  }
  if (failed) throw BatchError(std::move(errors));
}

StageRegistration::StageRegistration(const char* name, const char* description, StageFactory factory) {
  Registry::instance().add(StageInfo{name, description, "", std::move(factory)});
}

Registry& Registry::instance() {
  static Registry registry;
  return registry;
}

void Registry::add(StageInfo info) {
  std::lock_guard lock(mutex_);
  info.origin = loading_.empty() ? "built-in" : loading_;
  if (stages_.count(info.name)) {
    // Throwing from a static initialiser would abort; the loader reports it.
    clashes_.push_back(info.name + " (already registered by " + stages_[info.name].origin + ")");
    return;
  }
  stages_[info.name] = std::move(info);
}

const StageInfo* Registry::find(const std::string& name) const {
  std::lock_guard lock(mutex_);
  auto it = stages_.find(name);
  return it == stages_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, info] : stages_) out.push_back(name);
  return out;
}

std::vector<const StageInfo*> Registry::all() const {
  std::lock_guard lock(mutex_);
  std::vector<const StageInfo*> out;
  for (const auto& [name, info] : stages_) out.push_back(&info);
  return out;
}

std::unique_ptr<Stage> Registry::create(const std::string& name, Params& params) const {
  const StageInfo* info = find(name);
  if (!info) throw std::invalid_argument("unknown stage '" + name + "'");
  std::unique_ptr<Stage> stage = info->factory();
  stage->name_ = name;
  stage->declare(params);
  return stage;
}

void Registry::load_plugin(const std::filesystem::path& file) {
  std::lock_guard lock(mutex_);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw PluginError("plugin " + file.string() + ": file not found");
  if (std::filesystem::is_directory(file, ec))
    throw PluginError("plugin " + file.string() + ": is a folder; name a .so file or use load_plugins");
  const std::string key = std::filesystem::canonical(file, ec).string();
  if (std::find(loaded_plugins_.begin(), loaded_plugins_.end(), key) != loaded_plugins_.end()) return;

  auto before = stages_;
  loading_ = file.string();
  clashes_.clear();
  dlerror();
  void* handle = dlopen(key.c_str(), RTLD_NOW | RTLD_LOCAL);
  loading_.clear();
  auto reject = [&](const std::string& why) {
    stages_ = std::move(before);  // drop whatever this file registered
    if (handle) dlclose(handle);
    throw PluginError("plugin " + file.string() + ": " + why);
  };
  if (!handle) {
    const char* err = dlerror();
    reject(std::string("cannot be loaded: ") + (err ? err : "unknown dlopen error"));
  }
  using AbiFn = int (*)();
  using VersionFn = const char* (*)();
  auto abi = reinterpret_cast<AbiFn>(dlsym(handle, NT_PLUGIN_ABI_SYMBOL));
  auto version = reinterpret_cast<VersionFn>(dlsym(handle, NT_PLUGIN_CORE_VERSION_SYMBOL));
  if (!abi)
    reject("not a neuraltailor plugin (no " NT_PLUGIN_ABI_SYMBOL
           " symbol; build it with neuraltailor_add_stage_plugin)");
  if (abi() != NT_ABI_VERSION) {
    std::ostringstream why;
    why << "built for plugin ABI " << abi() << " (core " << (version ? version() : "?") << "), this is ABI "
        << NT_ABI_VERSION << " (core " << NT_VERSION << "); rebuild the plugin against this neuraltailor";
    reject(why.str());
  }
  if (!clashes_.empty()) {
    reject("registers stages that already exist: " + join(clashes_));
  }
  if (stages_.size() == before.size()) reject("registers no stage (no NT_REGISTER_STAGE line?)");
  loaded_plugins_.push_back(key);
  // The handle stays open for the life of the process: its stages live in it.
}

void Registry::load_plugins(const std::filesystem::path& folder_or_file) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder_or_file, ec)) {
    load_plugin(folder_or_file);
    return;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder_or_file, ec)) {
    const std::string fname = entry.path().filename().string();
    if (fname.rfind("libneuraltailor_stage_", 0) == 0 && entry.path().extension() == ".so")
      files.push_back(entry.path());
  }
  if (ec) throw PluginError("plugin folder " + folder_or_file.string() + ": " + ec.message());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) load_plugin(f);
}

void Registry::load_plugins_from_environment() {
  const char* env = std::getenv("NEURALTAILOR_PLUGIN_PATH");
  if (!env || !*env) return;
  std::stringstream in(env);
  std::string entry;
  while (std::getline(in, entry, ':')) {
    if (entry.empty()) continue;
    try {
      load_plugins(entry);
    } catch (const PluginError& e) {
      throw PluginError(std::string(e.what()) + " (from NEURALTAILOR_PLUGIN_PATH)");
    }
  }
}

}  // namespace nt
