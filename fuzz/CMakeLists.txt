# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets for every reader (scripts/fuzz.sh builds and runs them).
# Configure with clang: CC=clang CXX=clang++ cmake -DNEURALTAILOR_FUZZ=ON
# (scripts/fuzz.sh does), which also instruments the libraries they read with.
foreach(target fuzz_scan fuzz_specification fuzz_config)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_specification PRIVATE neuraltailor_garment)
target_link_libraries(fuzz_config PRIVATE neuraltailor_stages neuraltailor_core)
target_link_libraries(fuzz_scan PRIVATE neuraltailor_scan)
# model.json needs the networks (a build with NEURALTAILOR_WITH_TORCH).
if(TARGET neuraltailor_nn)
  add_executable(fuzz_model fuzz_model.cpp)
  target_link_options(fuzz_model PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_model PRIVATE neuraltailor_nn)
endif()
