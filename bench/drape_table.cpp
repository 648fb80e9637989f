// SPDX-License-Identifier: BSD-3-Clause
// The simulator's speed and quality per garment type, as a table: seeds
// 1..N of every type of configs/synth/types (the designs bench_drape draws),
// meshed at 1.75 cm and draped on the default body on one core. Per type: how
// many passed the quality gates, CPU seconds per garment (median and mean),
// frames, and the mean strain of the mesh edges at the end. With --save DIR the draped positions are
// kept; with --compare DIR (a folder another build or other settings saved)
// the symmetric Chamfer distance between each garment's two drapes is
// reported too, so that
// a faster solver can be checked to give the same garments.
//
//   drape_table --seeds 10 [--substeps S] [--stretch-iterations K] [--stitch-ramp S] [--gravity-ramp S] [--min-frames N] [--damping PER_S] [--max-frames N] [--simd on|off] [--save DIR] [--compare DIR]

#include "scan/sampling.hpp"
#include "synth/body.hpp"
#include "synth/collision.hpp"
#include "synth/drape.hpp"
#include "synth/garment_type.hpp"
#include "synth/panel_mesh.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace nt::synth;
namespace fs = std::filesystem;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void save(const fs::path& file, const Vertices& x) {
  std::ofstream out(file, std::ios::binary);
  const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> rows = x;
  out.write(reinterpret_cast<const char*>(rows.data()), std::streamsize(rows.size() * sizeof(double)));
}

// The symmetric Chamfer distance (PCL's kd-tree, scan/sampling) between this
// drape's vertices and the ones saved in `file`; negative when the
// file is missing or of another size.
double chamfer_to_saved(const fs::path& file, const Vertices& x) {
  std::ifstream in(file, std::ios::binary);
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> rows(x.rows(), 3);
  if (!in || fs::file_size(file) != std::uintmax_t(rows.size() * sizeof(double))) return -1;
  in.read(reinterpret_cast<char*>(rows.data()), std::streamsize(rows.size() * sizeof(double)));
  return nt::chamfer_distance(rows.cast<float>(), x.cast<float>()).symmetric();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

int usage() {
  std::cerr << "usage: drape_table [--seeds N] [--substeps S] [--stretch-iterations K] [--stitch-ramp S] [--gravity-ramp S] [--min-frames N] [--damping PER_S] [--max-frames N] [--simd on|off] [--save DIR] [--compare DIR]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  DrapeSettings settings;
  fs::path save_dir, compare_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage();
    const char* v = argv[++i];
    if (a == "--seeds") seeds = std::atoi(v);
    else if (a == "--substeps") settings.substeps = std::atoi(v);
    else if (a == "--stretch-iterations") settings.stretch_iterations = std::atoi(v);
    else if (a == "--stitch-ramp") settings.stitch_ramp_s = std::atof(v);
    else if (a == "--gravity-ramp") settings.gravity_ramp_s = std::atof(v);
    else if (a == "--min-frames") settings.min_frames = std::atoi(v);
    else if (a == "--damping") settings.damping_per_s = std::atof(v);
    else if (a == "--max-frames") settings.max_frames = std::atoi(v);
    else if (a == "--simd") settings.simd = std::string(v) != "off";
    else if (a == "--save") save_dir = v;
    else if (a == "--compare") compare_dir = v;
    else return usage();
  }
  if (seeds < 1) return usage();
  if (!save_dir.empty()) fs::create_directories(save_dir);

  const Body body = load_body();
  const Landmarks landmarks = measure_landmarks(body);
  const DistanceField field = DistanceField::build_cached(body.vertices, body.faces,
                                                          fs::temp_directory_path() / "neuraltailor_bench_cache");
  std::printf(
      "| type | garments | passed | median s | mean s | mean frames | of them sewing | mean strain %% | largest top "
      "sink cm | largest median sink cm |%s\n",
              compare_dir.empty() ? "" : " mean Chamfer to saved cm | largest cm |");
  std::printf("|---|---|---|---|---|---|---|---|---|---|%s\n", compare_dir.empty() ? "" : "---|---|");
  int all = 0, all_passed = 0;
  std::vector<double> all_seconds, all_deviation;
  for (const GarmentType& type : load_garment_types(fs::path(NT_SOURCE_DIR) / "configs" / "synth" / "types")) {
    std::vector<double> seconds, frames, sewing, strain, deviation, top_sink, median_sink;
    int passed = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const ClothMesh cloth = cloth_mesh(mesh_pattern(sample_pattern(type, std::uint64_t(seed), landmarks)));
      const double start = cpu_seconds();
      const DrapeResult r = drape(cloth, field, settings);
      seconds.push_back(cpu_seconds() - start);
      frames.push_back(r.frames);
      sewing.push_back(r.sewing_frames);
      strain.push_back(r.mean_strain);
      top_sink.push_back(r.top_sink_cm);
      median_sink.push_back(r.median_sink_cm);
      passed += r.passed;
      const std::string name = type.name + "_" + std::to_string(seed) + ".bin";
      if (!save_dir.empty()) save(save_dir / name, r.positions);
      if (!compare_dir.empty()) deviation.push_back(chamfer_to_saved(compare_dir / name, r.positions));
    }
    all += seeds, all_passed += passed;
    all_seconds.insert(all_seconds.end(), seconds.begin(), seconds.end());
    all_deviation.insert(all_deviation.end(), deviation.begin(), deviation.end());
    std::printf("| %s | %d | %d | %.3f | %.3f | %.1f | %.1f | %.3f | %.1f | %.1f |", type.name.c_str(), seeds, passed,
                median(seconds), mean(seconds), mean(frames), mean(sewing), 100 * mean(strain),
                *std::max_element(top_sink.begin(), top_sink.end()),
                *std::max_element(median_sink.begin(), median_sink.end()));
    if (!compare_dir.empty())
      std::printf(" %.2f | %.2f |", mean(deviation), *std::max_element(deviation.begin(), deviation.end()));
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("| all | %d | %d | %.3f | %.3f | | | | | |", all, all_passed, median(all_seconds), mean(all_seconds));
  if (!compare_dir.empty())
    std::printf(" %.2f | %.2f |", mean(all_deviation), *std::max_element(all_deviation.begin(), all_deviation.end()));
  std::printf("\n");
}
