// Draping time on one core: a tube skirt and a two-panel sleeveless top
// (shoulder and side seams), each at ~2,000 and ~4,000 vertices, on the
// MakeHuman default body. The body's distance field is built once (cached in the
// system's temporary folder) and not timed.
//
//   bench_drape --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "synth/body.hpp"
#include "synth/cloth_shapes.hpp"
#include "synth/collision.hpp"
#include "synth/drape.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>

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

BENCHMARK(BM_DrapeTubeSkirt)->Arg(190)->Arg(135)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(7);
BENCHMARK(BM_DrapeTwoPanelTop)->Arg(160)->Arg(115)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(7);

}  // namespace

BENCHMARK_MAIN();
