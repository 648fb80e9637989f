// SPDX-License-Identifier: BSD-3-Clause
// The paper-size NeuralTailor on the CPU, 2 torch threads, single-threaded BLAS:
// inference per garment at batch 1 and 16 (2000 points), training samples per
// second (forward + backward + Adam step), and the two EdgeConv implementations.
// The second argument of inference and train_step is how many of the 23 panel
// slots are decoded: 5, as `run` and training decode a garment of the training
// set (5.3 panels on average; nn::decode_present, the target's presence), or
// all 23.
//
//   bench_nn --benchmark_counters_tabular=true

#include "nn/edge_conv.hpp"
#include "nn/losses.hpp"
#include "nn/models.hpp"
#include "nn/threads.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <dlfcn.h>

namespace {

using namespace nt::nn;

constexpr int64_t kPoints = 2000;
constexpr int64_t kSlots = 23;

// The first `present` slots of each garment, or undefined (decode all).
torch::Tensor first_slots(int64_t batch, int64_t present) {
  if (present >= kSlots) return {};
  return (torch::arange(kSlots) < present).unsqueeze(0).expand({batch, kSlots}).contiguous();
}

void inference(benchmark::State& state) {
  const int64_t batch = state.range(0);
  torch::manual_seed(1);
  NeuralTailor model(NeuralTailorOptions{});
  model->eval();
  const torch::Tensor points = torch::randn({batch, kPoints, 3});
  const torch::Tensor decoded = first_slots(batch, state.range(1));
  c10::InferenceMode guard;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(model->forward(points, decoded).edges.data_ptr());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["ms_per_garment"] = 1e3 * seconds / static_cast<double>(state.iterations() * batch);
}
BENCHMARK(inference)->Args({1, 5})->Args({16, 5})->Args({1, kSlots})->Args({16, kSlots})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void train_step(benchmark::State& state) {
  const int64_t batch = state.range(0);
  torch::manual_seed(2);
  NeuralTailor model(NeuralTailorOptions{});
  model->train();
  torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(2e-3));
  const torch::Tensor points = torch::randn({batch, kPoints, 3});
  ShapeTargets targets;
  targets.edges = torch::randn({batch, 23, 14, 4});
  targets.placement = torch::rand({batch, 23, 7});
  // The first state.range(1) slots present, with 3 to 14 edges.
  targets.edge_counts = torch::randint(3, 15, {batch, 23}, torch::kInt64) *
                        (torch::arange(kSlots) < state.range(1)).to(torch::kInt64).unsqueeze(0);
  targets.present = (targets.edge_counts > 0).to(torch::kFloat32);
  targets.real_rows = (torch::arange(14).unsqueeze(0).unsqueeze(0) < targets.edge_counts.unsqueeze(-1)).to(torch::kFloat32);
  targets.placement_min = torch::zeros({7});
  targets.placement_range = torch::ones({7});
  targets.scale = LossScale{targets.real_rows.sum().item<double>() / double(batch),
                            targets.present.sum().item<double>() / double(batch)};
  for (auto _ : state) {
    adam.zero_grad();
    const ShapeLosses l = shape_losses(model->forward(points, targets.present), targets);
    l.total.backward();
    adam.step();
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * batch), benchmark::Counter::kIsRate);
}
BENCHMARK(train_step)->Args({8, 5})->Args({8, kSlots})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

// The second encoder layer (150 -> 150 features), batch 1, 2000 points.
void edge_conv(benchmark::State& state, bool efficient, bool gradients) {
  torch::manual_seed(3);
  EdgeConvOptions o;
  o.in = 150;
  EdgeConv conv(o);
  const torch::Tensor x = torch::randn({1, kPoints, 150});
  for (auto _ : state) {
    if (gradients) {
      const torch::Tensor y = efficient ? conv->forward_efficient(x) : conv->forward_direct(x);
      y.sum().backward();
    } else {
      c10::InferenceMode guard;
      benchmark::DoNotOptimize((efficient ? conv->forward_efficient(x) : conv->forward_direct(x)).data_ptr());
    }
  }
}
BENCHMARK_CAPTURE(edge_conv, direct_inference, false, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(edge_conv, efficient_inference, true, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(edge_conv, direct_training, false, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(edge_conv, efficient_training, true, true)->Unit(benchmark::kMillisecond)->UseRealTime();

// Raw BLAS speed for reference: the per-edge Linear of EdgeConv (10000 x 200 x 200).
void matmul(benchmark::State& state) {
  const torch::Tensor a = torch::randn({10000, 200}), b = torch::randn({200, 200});
  c10::InferenceMode guard;
  for (auto _ : state) benchmark::DoNotOptimize(torch::mm(a, b).data_ptr());
  state.counters["GFLOPS"] = benchmark::Counter(static_cast<double>(state.iterations()) * 2 * 10000 * 200 * 200 * 1e-9,
                                                benchmark::Counter::kIsRate);
}
BENCHMARK(matmul)->Unit(benchmark::kMillisecond)->UseRealTime();

// The encoder's neighbour search (the points among themselves: half the
// products), and the same as queries against the points.
void knn(benchmark::State& state) {
  const torch::Tensor x = torch::randn({kPoints, state.range(0)});
  c10::InferenceMode guard;
  for (auto _ : state) benchmark::DoNotOptimize(nearest_neighbours(x, 5).data_ptr());
}
BENCHMARK(knn)->Arg(3)->Arg(150)->Unit(benchmark::kMillisecond)->UseRealTime();

void knn_queries(benchmark::State& state) {
  const torch::Tensor x = torch::randn({kPoints, state.range(0)});
  c10::InferenceMode guard;
  for (auto _ : state) benchmark::DoNotOptimize(nearest_neighbours(x, x, 5).data_ptr());
}
BENCHMARK(knn_queries)->Arg(3)->Arg(150)->Unit(benchmark::kMillisecond)->UseRealTime();

void topk(benchmark::State& state) {
  const torch::Tensor x = torch::randn({kPoints, kPoints});
  c10::InferenceMode guard;
  for (auto _ : state) benchmark::DoNotOptimize(std::get<1>(x.topk(5, 1, false, false)).data_ptr());
}
BENCHMARK(topk)->Unit(benchmark::kMillisecond)->UseRealTime();

// The model's parts at batch 1, inference.
void part(benchmark::State& state, int which) {
  torch::manual_seed(4);
  NeuralTailorOptions o;
  PointEncoder encoder(o.encoder);
  AttentionPooling attention(o.encoder.out_features(), o.panel_classes, o.attention_hidden, o.decoder.code);
  PanelDecoder decoder(o.decoder);
  c10::InferenceMode guard;
  const torch::Tensor points = torch::randn({1, kPoints, 3});
  const torch::Tensor features = torch::randn({1, kPoints, 153});
  const torch::Tensor codes = torch::randn({23, 250});
  for (auto _ : state) {
    if (which == 0) benchmark::DoNotOptimize(encoder->forward(points).data_ptr());
    if (which == 1) benchmark::DoNotOptimize(attention->forward(features).first.data_ptr());
    if (which == 2) benchmark::DoNotOptimize(decoder->forward(codes).edges.data_ptr());
  }
}
BENCHMARK_CAPTURE(part, encoder, 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(part, attention, 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(part, decoder, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  const char* threads = std::getenv("NT_BENCH_THREADS");
  nt::nn::configure_threads(threads ? std::atoi(threads) : 2);
  if (auto get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads")))
    std::fprintf(stderr, "openblas threads %d, torch threads %d\n", get(), at::get_num_threads());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
