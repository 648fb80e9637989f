# SPDX-License-Identifier: BSD-3-Clause
add_library(neuraltailor_stages SHARED
  builtin.cpp
  io/faux.cpp
  io/load_pattern.cpp
  io/load_scan.cpp
  io/write_cloud.cpp
  io/write_mesh.cpp
  io/write_pattern.cpp
  noise/gaussian.cpp
  pcl/align.cpp
  pcl/filter.cpp
  pcl/resample.cpp
  post/fallback.cpp
  post/symmetry.cpp)
add_library(neuraltailor::stages ALIAS neuraltailor_stages)
target_include_directories(neuraltailor_stages PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(neuraltailor_stages SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(neuraltailor_stages PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(neuraltailor_stages PUBLIC neuraltailor_core PRIVATE neuraltailor_scan neuraltailor_cutting ${PCL_LIBRARIES})
if(TARGET neuraltailor_synth)
  target_sources(neuraltailor_stages PRIVATE
    noise/scan_imitation.cpp post/refit.cpp synth/drape.cpp synth/sample_design.cpp synth/write_sample.cpp)
  target_link_libraries(neuraltailor_stages PRIVATE neuraltailor_synth)
endif()
set_target_properties(neuraltailor_stages PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${NT_ABI_VERSION})
if(TARGET neuraltailor_nn)
  target_sources(neuraltailor_stages PRIVATE nn/model_option.cpp nn/encode.cpp nn/decode_panels.cpp nn/classify_stitches.cpp
    nn/place_by_points.cpp)
  target_link_libraries(neuraltailor_stages PRIVATE neuraltailor_nn)
endif()
