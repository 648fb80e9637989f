// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Threads of the networks. LibTorch here calls OpenBLAS built with pthreads:
// its own pool would fight torch's for the cores, so BLAS stays on one thread
// and torch's intra-op pool (n threads) is the only parallelism.
//
//   nt::nn::configure_threads(2);   // once, before the first model runs

#include <cstdint>
#include <functional>

namespace nt::nn {

// OpenBLAS to 1 thread (found at run time, no link dependency), torch to n >= 1.
// Also tells glibc malloc to keep freed blocks up to 32 MB in the heap: the
// networks free and re-allocate such tensors many times per forward, and fresh
// mappings cost their page faults every time (measured: half of an inference).
// On a machine shared with other work, start the process with
// OMP_WAIT_POLICY=passive: torch's OpenMP threads otherwise spin while waiting,
// and with fewer free cores than threads every parallel region waits for a
// descheduled spinner (measured here: 10x slower, erratic).
void configure_threads(int n);

// Runs work(i) for i in [0, count). Without gradient recording and with more
// than one torch thread, items run concurrently on torch's pool, each with
// single-threaded BLAS (one large matrix product would otherwise use one core
// only); with gradients they run in order on the calling thread.
void for_each_item(int64_t count, const std::function<void(int64_t)>& work);

// How many concurrent items for_each_item would use now (1 when recording gradients).
int64_t item_parallelism();

}  // namespace nt::nn
