# SPDX-License-Identifier: BSD-3-Clause
# Scans through PCL: reading meshes and point clouds, sampling them, Chamfer
# distances, PLY writing, and cutting panels into triangles.
add_library(neuraltailor_scan SHARED
  panel_triangles.cpp
  sampling.cpp
  scan_io.cpp)
add_library(neuraltailor::scan ALIAS neuraltailor_scan)
target_include_directories(neuraltailor_scan PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(neuraltailor_scan SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_compile_definitions(neuraltailor_scan PUBLIC ${PCL_DEFINITIONS})
target_link_libraries(neuraltailor_scan PUBLIC neuraltailor_garment ${PCL_LIBRARIES})
set_target_properties(neuraltailor_scan PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${NT_ABI_VERSION})
