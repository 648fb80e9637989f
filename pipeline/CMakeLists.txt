# SPDX-License-Identifier: BSD-3-Clause
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/pipeline/version.hpp @ONLY)

# The YAML layer every config file is read with (pipelines, the commands'
# sections, garment types): file:line:column, alias limits, unknown keys with
# the nearest known one. yaml-cpp stays inside it.
add_library(neuraltailor_config SHARED config.cpp suggest.cpp)
add_library(neuraltailor::config ALIAS neuraltailor_config)
target_include_directories(neuraltailor_config PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor>)
target_link_libraries(neuraltailor_config PRIVATE yaml-cpp)
set_target_properties(neuraltailor_config PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${NT_ABI_VERSION})

add_library(neuraltailor_core SHARED
  packet.cpp
  params.cpp
  pipeline.cpp
  progress.cpp
  registry.cpp
  runner.cpp)
add_library(neuraltailor::core ALIAS neuraltailor_core)
target_include_directories(neuraltailor_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor>)
target_link_libraries(neuraltailor_core
  PUBLIC neuraltailor_config neuraltailor_garment Eigen3::Eigen
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
set_target_properties(neuraltailor_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${NT_ABI_VERSION})
