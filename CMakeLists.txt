# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.18)
project(neuraltailor VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings, once for every target (the project's own code; system headers of
# LibTorch, PCL and CGAL are included as such and stay quiet).
add_compile_options($<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU,Clang>>:-Wall$<SEMICOLON>-Wextra>)

option(NEURALTAILOR_BUILD_TESTS "Build the tests" ON)
# libFuzzer targets under fuzz/ (clang only; scripts/fuzz.sh).
option(NEURALTAILOR_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(NEURALTAILOR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NEURALTAILOR_FUZZ needs clang: CC=clang CXX=clang++ cmake ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()
option(NEURALTAILOR_WITH_PCL "Build the PCL stages, the runner and the command (off: garment/ and nn/ only)" ON)

include(GNUInstallDirs)
set(NT_ABI_VERSION 4)
# Installed libraries find each other relative to the executable.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(garment)
add_subdirectory(cutting)

option(NEURALTAILOR_WITH_TORCH "Build the networks (nn/)" ON)
if(NEURALTAILOR_WITH_TORCH AND EXISTS ${PROJECT_SOURCE_DIR}/nn/CMakeLists.txt)
  find_package(Torch REQUIRED)
  add_subdirectory(nn)
endif()
# The framework needs neither PCL nor the networks; its YAML layer is shared
# with synth/ (garment type files).
find_package(yaml-cpp REQUIRED)
add_subdirectory(pipeline)

option(NEURALTAILOR_WITH_SYNTH "Build the synthetic garment generator (synth/)" ON)
if(NEURALTAILOR_WITH_SYNTH AND EXISTS ${PROJECT_SOURCE_DIR}/synth/CMakeLists.txt)
  add_subdirectory(synth)
endif()

if(NEURALTAILOR_WITH_PCL)
  find_package(PCL 1.12 REQUIRED COMPONENTS common io filters kdtree search sample_consensus surface)
  # Debian's PCL is built as C++14, where Eigen gives its clouds and points a
  # class operator new/delete (aligned malloc/free); in C++17 Eigen leaves
  # them to the global ones. Code that includes PCL uses PCL's choice, or a
  # cloud PCL allocates is freed by the other allocator (AddressSanitizer:
  # alloc-dealloc-mismatch, in PCL's EarClipping).
  list(APPEND PCL_DEFINITIONS -DEIGEN_HAS_CXX17_OVERALIGN=0)
  add_subdirectory(scan)
  add_subdirectory(stages)
  add_subdirectory(apps)
  add_subdirectory(plugins)
  include(cmake/install.cmake)
  if(NEURALTAILOR_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()

if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(NEURALTAILOR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
