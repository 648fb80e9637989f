// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One object per file for the whole process: built the first time a thread
// asks for it, then shared read-only by every thread (trained models, the body
// and its distance field). Keys are the file's absolute, normalised path.
//
//   static nt::ProcessCache<Model> models;
//   const Model& m = models.get(folder, [&] { return load(folder); });

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace nt {

template <class T>
class ProcessCache {
 public:
  // `make` returns a T or a std::unique_ptr<T>; if it throws, nothing is kept
  // and the next call tries again.
  template <class Make>
  const T& get(const std::filesystem::path& file, Make&& make) {
    std::lock_guard lock(mutex_);
    std::unique_ptr<T>& slot = loaded_[std::filesystem::absolute(file).lexically_normal().string()];
    if (!slot) slot = to_unique(make());
    return *slot;
  }

 private:
  static std::unique_ptr<T> to_unique(std::unique_ptr<T> p) { return p; }
  static std::unique_ptr<T> to_unique(T&& value) { return std::make_unique<T>(std::move(value)); }

  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<T>> loaded_;
};

}  // namespace nt
