# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks (Google Benchmark). bench_nn: the paper-size NeuralTailor on the CPU.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: no benchmarks")
  return()
endif()

if(TARGET neuraltailor_nn)
  add_executable(bench_nn bench_nn.cpp)
  target_link_libraries(bench_nn PRIVATE neuraltailor_nn benchmark::benchmark)
endif()

# bench_drape: the cloth simulator on the default body, one core.
if(TARGET neuraltailor_synth)
  add_executable(bench_drape bench_drape.cpp)
  target_link_libraries(bench_drape PRIVATE neuraltailor_synth benchmark::benchmark)
  target_compile_definitions(bench_drape PRIVATE NT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# drape_table: pass rate and CPU time per garment type, and how far another
# build's or other settings' drapes lie from these (bench/results_drape.md).
if(TARGET neuraltailor_synth AND TARGET neuraltailor_scan)
  add_executable(drape_table drape_table.cpp)
  target_link_libraries(drape_table PRIVATE neuraltailor_synth neuraltailor_scan)
  target_compile_definitions(drape_table PRIVATE NT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
