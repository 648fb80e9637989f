// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/progress.hpp"

#include <unistd.h>

#include <cmath>

namespace nt {

std::string format_duration(double seconds) {
  char buf[32];
  if (seconds < 60) {
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  } else {
    const long s = std::lround(seconds);
    if (s >= 3600)
      std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else
      std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

Progress::Progress(size_t total, Mode mode, std::FILE* out)
    : total_(total), mode_(mode), out_(out), start_(std::chrono::steady_clock::now()) {}

Progress::Mode Progress::detect(std::FILE* out) { return isatty(fileno(out)) ? Mode::Bar : Mode::Lines; }

void Progress::done(const std::string& item, const std::string& status, double seconds, const std::string& detail) {
  std::lock_guard lock(mutex_);
  ++finished_;
  if (status == "ok")
    ++ok_;
  else if (status == "skipped")
    ++skipped_;
  else
    ++failed_;
  if (mode_ == Mode::Quiet) return;
  if (mode_ == Mode::Lines || status == "failed") {
    if (mode_ == Mode::Bar) std::fprintf(out_, "\r\033[K");
    std::fprintf(out_, "[%zu/%zu] %s %s (%.2f s)%s%s\n", finished_, total_, status.c_str(), item.c_str(), seconds,
                 detail.empty() ? "" : ": ", detail.c_str());
  }
  if (mode_ == Mode::Bar) draw();
  std::fflush(out_);
}

void Progress::draw() {
  const int width = 30;
  const double fraction = total_ ? double(finished_) / double(total_) : 1.0;
  const int filled = int(fraction * width);
  std::string bar(size_t(filled), '=');
  if (filled < width) bar += '>';
  bar.resize(size_t(width), ' ');
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string eta = "--";
  if (finished_ > 0 && finished_ < total_) {
    // Wall time per item so far, scaled to the items left.
    eta = format_duration(elapsed / double(finished_) * double(total_ - finished_));
  }
  std::fprintf(out_, "\r\033[K[%s] %zu/%zu %3.0f%%  ok %zu  skipped %zu  failed %zu  elapsed %s  left %s", bar.c_str(),
               finished_, total_, fraction * 100, ok_, skipped_, failed_, format_duration(elapsed).c_str(),
               eta.c_str());
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (mode_ == Mode::Bar) {
    std::fprintf(out_, "\n");
    std::fflush(out_);
  }
}

}  // namespace nt
