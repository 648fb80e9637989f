// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Data-parallel training over LibTorch's c10d with the Gloo backend: every
// process trains the same model on its share of each batch, and the gradients
// are summed across processes before each optimizer step, so that N processes
// take the steps one process would take on the whole batch.
//
// The processes find each other through the usual variables (a TCPStore on
// MASTER_ADDR:MASTER_PORT; RANK, WORLD_SIZE), so the same command trains across
// machines; `spawn_local_workers` starts the other ranks of one machine.
//
//   std::unique_ptr<nt::nn::DataParallel> dp = nt::nn::DataParallel::from_environment();
//   if (dp) dp->sum(flat_gradients);   // after backward, before the step

#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

namespace nt::nn {

class DataParallel {
 public:
  // The group the environment describes (WORLD_SIZE > 1), or null for one
  // process. Throws std::runtime_error naming the variable that is missing or wrong.
  static std::unique_ptr<DataParallel> from_environment();
  DataParallel(const std::string& address, int port, int rank, int world);
  ~DataParallel();
  DataParallel(const DataParallel&) = delete;
  DataParallel& operator=(const DataParallel&) = delete;

  int rank() const { return rank_; }
  int world() const { return world_; }
  // In place: the element-wise sum (or maximum) over the processes, of one
  // contiguous CPU tensor (flatten several into one buffer: one message).
  void sum(torch::Tensor& tensor);
  void max(torch::Tensor& tensor);
  // In place: rank 0's values everywhere, for any number of tensors.
  void broadcast(const std::vector<torch::Tensor>& tensors);

 private:
  struct Group;
  std::unique_ptr<Group> group_;
  int rank_ = 0, world_ = 1;
};

// One process's share of a batch: every world-th item starting at rank.
std::vector<int> shard_of_batch(const std::vector<int>& batch, int rank, int world);

// Starts ranks 1..n-1 of a local group: this executable again with `args`
// (without --nproc), RANK/WORLD_SIZE/MASTER_ADDR/MASTER_PORT set (a free port),
// and sets the same variables for this process, which becomes rank 0. Returns
// the children's process ids.
std::vector<int> spawn_local_workers(int n, const std::vector<std::string>& args);
// Waits for the children; the number of them that did not exit with 0.
int wait_for_workers(const std::vector<int>& pids);

}  // namespace nt::nn
