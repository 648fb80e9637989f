// SPDX-License-Identifier: BSD-3-Clause
#include "garment/process_cache.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace nt {
namespace {

TEST(ProcessCache, OneObjectPerFileHoweverItIsSpelt) {
  ProcessCache<int> cache;
  int made = 0;
  auto make = [&] { return ++made * 10; };
  const std::filesystem::path here = std::filesystem::current_path();
  const int& a = cache.get(here / "model", make);
  const int& b = cache.get(here / "sub" / ".." / "model", make);
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(a, 10);
  EXPECT_EQ(cache.get(here / "other", make), 20);
  EXPECT_EQ(made, 2);
}

TEST(ProcessCache, AFailedLoadKeepsNothingAndIsTriedAgain) {
  ProcessCache<int> cache;
  EXPECT_THROW(cache.get("broken", []() -> int { throw std::runtime_error("unreadable"); }), std::runtime_error);
  EXPECT_EQ(cache.get("broken", [] { return std::make_unique<int>(7); }), 7);
}

TEST(ProcessCache, ThreadsAskingAtOnceShareOneLoad) {
  ProcessCache<int> cache;
  std::atomic<int> made{0};
  std::vector<const int*> seen(8);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < seen.size(); ++i)
    threads.emplace_back([&, i] { seen[i] = &cache.get("body.obj", [&] { return ++made; }); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(made.load(), 1);
  for (const int* p : seen) EXPECT_EQ(p, seen[0]);
}

}  // namespace
}  // namespace nt
