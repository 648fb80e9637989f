// SPDX-License-Identifier: BSD-3-Clause
#include "nn/distributed.hpp"

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace nt::nn {

struct DataParallel::Group {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> gloo;
};

namespace {

int integer_variable(const char* name, int lowest) {
  const char* text = std::getenv(name);
  if (!text || !*text) throw std::runtime_error(std::string(name) + " is not set (data-parallel training needs it)");
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (*end || v < lowest || v > 1 << 30)
    throw std::runtime_error(std::string(name) + "=\"" + text +
                             "\" is not a whole number >= " + std::to_string(lowest));
  return int(v);
}

int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  if (s < 0) throw std::runtime_error("cannot open a socket to find a free port");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    ::close(s);
    throw std::runtime_error("cannot bind a socket to find a free port");
  }
  const int port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

}  // namespace

std::unique_ptr<DataParallel> DataParallel::from_environment() {
  const char* world_text = std::getenv("WORLD_SIZE");
  if (!world_text || !*world_text) return nullptr;
  const int world = integer_variable("WORLD_SIZE", 1);
  if (world == 1) return nullptr;
  const int rank = integer_variable("RANK", 0);
  if (rank >= world)
    throw std::runtime_error("RANK=" + std::to_string(rank) + " is not below WORLD_SIZE=" + std::to_string(world));
  const char* address = std::getenv("MASTER_ADDR");
  if (!address || !*address) throw std::runtime_error("MASTER_ADDR is not set (data-parallel training needs it)");
  const int port = integer_variable("MASTER_PORT", 1);
  return std::make_unique<DataParallel>(address, port, rank, world);
}

DataParallel::DataParallel(const std::string& address, int port, int rank, int world)
    : group_(std::make_unique<Group>()), rank_(rank), world_(world) {
  c10d::TCPStoreOptions o;
  o.port = static_cast<std::uint16_t>(port);
  o.isServer = rank == 0;
  o.numWorkers = world;
  o.timeout = std::chrono::minutes(10);
  try {
    group_->store = c10::make_intrusive<c10d::TCPStore>(address, o);
    auto options = c10d::ProcessGroupGloo::Options::create(std::chrono::minutes(30));
    options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname(address));
    options->threads = 1;
    group_->gloo = c10::make_intrusive<c10d::ProcessGroupGloo>(group_->store, rank, world, options);
  } catch (const std::exception& e) {
    throw std::runtime_error("data-parallel group at " + address + ":" + std::to_string(port) + " (rank " +
                             std::to_string(rank) + " of " + std::to_string(world) + "): " + e.what());
  }
}

DataParallel::~DataParallel() = default;

// A c10d collective takes a list of tensors as copies of one tensor (one per
// device), so each call here passes exactly one.
void DataParallel::sum(torch::Tensor& tensor) {
  std::vector<torch::Tensor> one{tensor};
  group_->gloo->allreduce(one)->wait();
}

void DataParallel::max(torch::Tensor& tensor) {
  std::vector<torch::Tensor> one{tensor};
  c10d::AllreduceOptions o;
  o.reduceOp = c10d::ReduceOp::MAX;
  group_->gloo->allreduce(one, o)->wait();
}

void DataParallel::broadcast(const std::vector<torch::Tensor>& tensors) {
  if (tensors.empty()) return;
  std::vector<torch::Tensor> flat;
  for (const auto& t : tensors) flat.push_back(t.reshape({-1}).to(torch::kFloat64));
  std::vector<torch::Tensor> one{torch::cat(flat)};
  group_->gloo->broadcast(one)->wait();
  int64_t offset = 0;
  torch::NoGradGuard no_grad;
  for (const auto& t : tensors) {
    t.copy_(one[0].narrow(0, offset, t.numel()).view(t.sizes()));  // a Tensor handle's copy_ is const
    offset += t.numel();
  }
}

std::vector<int> shard_of_batch(const std::vector<int>& batch, int rank, int world) {
  std::vector<int> out;
  for (size_t i = size_t(rank); i < batch.size(); i += size_t(world)) out.push_back(batch[i]);
  return out;
}

std::vector<int> spawn_local_workers(int n, const std::vector<std::string>& args) {
  if (n <= 1) return {};
  const std::string port = std::to_string(free_port());
  ::setenv("MASTER_ADDR", "127.0.0.1", 1);
  ::setenv("MASTER_PORT", port.c_str(), 1);
  ::setenv("WORLD_SIZE", std::to_string(n).c_str(), 1);
  std::vector<int> pids;
  for (int rank = 1; rank < n; ++rank) {
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("cannot start data-parallel worker " + std::to_string(rank));
    if (pid == 0) {
      ::setenv("RANK", std::to_string(rank).c_str(), 1);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv("/proc/self/exe", argv.data());
      ::_exit(127);
    }
    pids.push_back(int(pid));
  }
  ::setenv("RANK", "0", 1);
  return pids;
}

int wait_for_workers(const std::vector<int>& pids) {
  int failed = 0;
  for (int pid : pids) {
    int status = 0;
    if (::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
  }
  return failed;
}

}  // namespace nt::nn
