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

option(NEURALTAILOR_BUILD_TESTS "Build the tests" ON)
option(NEURALTAILOR_WITH_PCL "Build the PCL stages, the runner and the command (off: garment/ and nn/ only)" ON)

include(GNUInstallDirs)
set(NT_ABI_VERSION 1)
# Installed libraries find each other relative to the executable.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(garment)

if(NEURALTAILOR_WITH_PCL)
  find_package(yaml-cpp REQUIRED)
  find_package(PCL 1.12 REQUIRED COMPONENTS common io filters kdtree search sample_consensus)
  add_subdirectory(pipeline)
  add_subdirectory(stages)
  add_subdirectory(apps)
  add_subdirectory(plugins)
  include(cmake/install.cmake)
endif()

if(NEURALTAILOR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
