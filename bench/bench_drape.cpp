// SPDX-License-Identifier: BSD-3-Clause
// Draping time on one core, on the MakeHuman default body: a tube skirt and a
// two-panel sleeveless top (shoulder and side seams) at ~2,000 and ~4,000
// vertices, and one garment of every type of configs/synth/types (seeds 1-5,
// as the dataset would sample them, meshed at 1.75 cm). The body's distance
// field is built once (cached in the system's temporary folder) and not timed.
//
//   bench_drape --benchmark_report_aggregates_only=true

#include "synth/body.hpp"
#include "synth/cloth_shapes.hpp"
#include "synth/collision.hpp"
#include "synth/drape.hpp"
#include "synth/garment_type.hpp"
#include "synth/panel_mesh.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

namespace {

using namespace nt::synth;

struct Scene {
  Body body = load_body();
  Landmarks landmarks = measure_landmarks(body);
  DistanceField field = DistanceField::build_cached(
      body.vertices, body.faces, std::filesystem::temp_directory_path() / "neuraltailor_bench_cache");
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void run(benchmark::State& state, const ClothMesh& cloth) {
  DrapeResult r;
  for (auto _ : state) {
    r = drape(cloth, scene().field);
    benchmark::DoNotOptimize(r.positions.data());
  }
  state.counters["vertices"] = static_cast<double>(cloth.positions.rows());
  state.counters["frames"] = r.frames;
  state.counters["passed"] = r.passed;
  state.counters["max_stretch"] = r.max_stretch;
  state.counters["stitch_gap_cm"] = r.max_stitch_gap_cm;
}

// The argument is the mesh spacing in 1/100 cm: ~2,000 and ~4,000 vertices.
void BM_DrapeTubeSkirt(benchmark::State& state) {
  run(state, tube_skirt(scene().landmarks, 50, static_cast<double>(state.range(0)) / 100));
}
void BM_DrapeTwoPanelTop(benchmark::State& state) {
  run(state, two_panel_top(scene().landmarks, static_cast<double>(state.range(0)) / 100));
}

// One benchmark per garment type; repetitions draw seeds 1, 2, ... so the
// median is over designs, as in the dataset.
void register_garment_types() {
  const auto folder = std::filesystem::path(NT_SOURCE_DIR) / "configs" / "synth" / "types";
  for (const GarmentType& type : load_garment_types(folder)) {
    benchmark::RegisterBenchmark(("BM_DrapeType/" + type.name).c_str(),
                                 [type](benchmark::State& state) {
                                   static std::map<std::string, int> seed;
                                   const nt::Pattern pattern =
                                       sample_pattern(type, std::uint64_t(++seed[type.name]), scene().landmarks);
                                   run(state, cloth_mesh(mesh_pattern(pattern)));
                                 })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->Repetitions(5);
  }
}

BENCHMARK(BM_DrapeTubeSkirt)->Arg(190)->Arg(135)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(7);
BENCHMARK(BM_DrapeTwoPanelTop)->Arg(160)->Arg(115)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(7);

}  // namespace

int main(int argc, char** argv) {
  register_garment_types();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
