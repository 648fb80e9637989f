// SPDX-License-Identifier: BSD-3-Clause
// Data-parallel training: two processes, each on its half of a batch, give the
// gradient one process gets on the whole batch. The test starts two processes
// of this binary (the Worker test below, which does nothing when run alone).
#include "nn/distributed.hpp"
#include "nn/train_shape.hpp"
#include "nn_test_support.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace nt::nn {
namespace {

namespace fs = std::filesystem;

// Five garments (an odd count: the shares are 3 and 2) of two kinds.
std::vector<TrainingSample> samples() {
  const PanelClasses classes = PanelClasses::defaults();
  std::vector<TrainingSample> out;
  torch::manual_seed(11);
  for (int i = 0; i < 5; ++i) {
    TrainingSample s;
    s.id = "g" + std::to_string(i);
    s.type = i % 2 ? "tee" : "vest";
    s.truth = test::three_panel_pattern();
    if (i % 2 == 0) s.truth.panels.pop_back(), s.truth.stitches.pop_back();
    for (auto& panel : s.truth.panels)
      for (auto& v : panel.vertices) v *= 1.0 + 0.07 * i;
    s.tensors = pattern_to_tensors(s.truth, classes);
    s.points = torch::randn({64, 3}) * 20;
    s.centroid = Eigen::Vector3d::Zero();
    out.push_back(s);
  }
  return out;
}

// The gradient of the batch {0..4} as one flat vector, with the group `parallel` (or alone).
torch::Tensor gradient(DataParallel* parallel) {
  test::use_two_threads();
  const std::vector<TrainingSample> s = samples();
  std::vector<PatternTensors> tensors;
  std::vector<torch::Tensor> clouds;
  for (const auto& x : s) tensors.push_back(x.tensors), clouds.push_back(x.points);
  const Standardization stats = fit_standardization(tensors, clouds);
  torch::manual_seed(5);
  ShapeModel model{NeuralTailor(test::small_neuraltailor())};
  model.module().train();
  batch_gradients(model, s, {0, 1, 2, 3, 4}, stats, LossScale::of(tensors), PointDraw{48, 0, nullptr}, 0, {}, parallel);
  std::vector<torch::Tensor> grads;
  for (auto& p : model.module().parameters()) grads.push_back(p.grad().reshape({-1}));
  return torch::cat(grads).to(torch::kFloat64);
}

void write_tensor(const torch::Tensor& t, const fs::path& file) {
  std::ofstream out(file, std::ios::binary);
  const torch::Tensor c = t.contiguous();
  out.write(reinterpret_cast<const char*>(c.data_ptr<double>()), std::streamsize(c.numel() * sizeof(double)));
}

torch::Tensor read_tensor(const fs::path& file, int64_t n) {
  torch::Tensor t = torch::empty({n}, torch::kFloat64);
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(t.data_ptr<double>()), std::streamsize(n * sizeof(double)));
  return in ? t : torch::Tensor();
}

TEST(DataParallel, Worker) {
  const char* out = std::getenv("NT_DP_TEST_OUT");
  if (!out) GTEST_SKIP() << "a worker of DataParallel.TwoProcessesGiveTheWholeBatchGradient";
  const auto group = DataParallel::from_environment();
  ASSERT_NE(group, nullptr);
  write_tensor(gradient(group.get()), fs::path(out) / ("rank" + std::to_string(group->rank())));
}

TEST(DataParallel, TwoProcessesGiveTheWholeBatchGradient) {
  const torch::Tensor whole = gradient(nullptr);
  ASSERT_GT(whole.abs().max().item<double>(), 1e-3);
  test::ScratchDir dir;
  // Rank 0 and rank 1 alike as children of this test (spawn_local_workers starts ranks 1..n-1 only).
  const std::vector<std::string> args{"test_nn", "--gtest_filter=DataParallel.Worker"};
  ::setenv("NT_DP_TEST_OUT", dir.path().c_str(), 1);
  const std::vector<int> workers = spawn_local_workers(2, args);
  const pid_t rank0 = ::fork();
  if (rank0 == 0) {
    std::vector<char*> argv{const_cast<char*>(args[0].c_str()), const_cast<char*>(args[1].c_str()), nullptr};
    ::execv("/proc/self/exe", argv.data());
    ::_exit(127);
  }
  EXPECT_EQ(wait_for_workers({int(rank0)}), 0);
  EXPECT_EQ(wait_for_workers(workers), 0);
  for (const char* v : {"NT_DP_TEST_OUT", "MASTER_ADDR", "MASTER_PORT", "WORLD_SIZE", "RANK"}) ::unsetenv(v);
  for (int rank = 0; rank < 2; ++rank) {
    const torch::Tensor g = read_tensor(dir.path() / ("rank" + std::to_string(rank)), whole.numel());
    ASSERT_TRUE(g.defined()) << "rank " << rank << " wrote no gradient";
    const double difference = (g - whole).abs().max().item<double>();
    EXPECT_LT(difference, 1e-5 * whole.abs().max().item<double>()) << "rank " << rank;
  }
  // The shares alone are not the whole: the sum over the processes matters.
  EXPECT_EQ(shard_of_batch({0, 1, 2, 3, 4}, 1, 2), (std::vector<int>{1, 3}));
}

}  // namespace
}  // namespace nt::nn
