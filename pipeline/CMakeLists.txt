# SPDX-License-Identifier: BSD-3-Clause
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/pipeline/version.hpp @ONLY)

add_library(neuraltailor_core SHARED
  config.cpp
  packet.cpp
  params.cpp
  pipeline.cpp
  progress.cpp
  registry.cpp
  runner.cpp
  suggest.cpp)
add_library(neuraltailor::core ALIAS neuraltailor_core)
target_include_directories(neuraltailor_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor>)
target_link_libraries(neuraltailor_core
  PUBLIC neuraltailor_garment Eigen3::Eigen
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
set_target_properties(neuraltailor_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${NT_ABI_VERSION})
