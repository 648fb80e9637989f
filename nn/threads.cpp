// SPDX-License-Identifier: BSD-3-Clause
#include "nn/threads.hpp"

#include <ATen/Parallel.h>
#include <c10/core/GradMode.h>
#include <c10/core/InferenceMode.h>

#include <dlfcn.h>
#include <malloc.h>

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

namespace nt::nn {

void configure_threads(int n) {
  if (n < 1) throw std::invalid_argument("configure_threads: need at least 1 thread, got " + std::to_string(n));
  ::setenv("OPENBLAS_NUM_THREADS", "1", 1);  // for a BLAS loaded later
  using SetThreads = void (*)(int);
  for (const char* symbol : {"openblas_set_num_threads", "goto_set_num_threads"}) {
    if (auto set = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, symbol))) {
      set(1);
      break;
    }
  }
  at::set_num_threads(n);
  // Tensors of a few MB are allocated and freed many times per forward. Above
  // glibc's mmap threshold each one is a fresh mapping whose pages fault in on
  // first touch (half of an inference's time, measured); keeping freed blocks in
  // the heap reuses them.
  ::mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  ::mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
}

int64_t item_parallelism() {
  if (c10::GradMode::is_enabled() || at::in_parallel_region()) return 1;
  return at::get_num_threads();
}

void for_each_item(int64_t count, const std::function<void(int64_t)>& work) {
  if (count <= 0) return;
  if (item_parallelism() <= 1 || count == 1) {
    for (int64_t i = 0; i < count; ++i) work(i);
    return;
  }
  // The pool's threads do not inherit the caller's autograd modes.
  const bool inference = c10::InferenceMode::is_enabled();
  at::parallel_for(0, count, 1, [&](int64_t begin, int64_t end) {
    // InferenceMode(false) would switch gradients on: take one guard or the other.
    std::optional<c10::InferenceMode> inference_mode;
    std::optional<c10::AutoGradMode> no_grad;
    if (inference)
      inference_mode.emplace();
    else
      no_grad.emplace(false);
    for (int64_t i = begin; i < end; ++i) work(i);
  });
}

}  // namespace nt::nn
