// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Progress of a long run: a bar redrawn in place on a terminal, plain lines otherwise.

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace nt {

class Progress {
 public:
  enum class Mode { Bar, Lines, Quiet };
  Progress(size_t total, Mode mode, std::FILE* out = stderr);
  static Mode detect(std::FILE* out = stderr);  // Bar on a terminal, else Lines

  // One finished item; status is "ok", "skipped" or "failed".
  void done(const std::string& item, const std::string& status, double seconds, const std::string& detail = "");
  void finish();

 private:
  void draw();
  size_t total_, finished_ = 0, ok_ = 0, skipped_ = 0, failed_ = 0;
  Mode mode_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

std::string format_duration(double seconds);  // "1:02:03", "2:03", "4.2 s"

}  // namespace nt
