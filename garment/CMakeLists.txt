# SPDX-License-Identifier: BSD-3-Clause
# The garment domain library: patterns, placement math, panel classes,
# specification.json read/write, SVG drawing, the pieces of the cutting table.
# Eigen, nlohmann-json and (header-only, privately) Boost.Geometry.
add_library(neuraltailor_garment SHARED
  alignment.cpp
  chart.cpp
  cutting.cpp
  atomic_file.cpp
  edge_loops.cpp
  geometry.cpp
  json_io.cpp
  metrics.cpp
  panel_classes.cpp
  pattern.cpp
  sheet_layout.cpp
  placement.cpp
  specification.cpp
  svg.cpp
  symmetry.cpp
  validate.cpp
  mesh_io.cpp
  mesh_sampling.cpp
  dataset.cpp
)
add_library(neuraltailor::garment ALIAS neuraltailor_garment)

target_compile_features(neuraltailor_garment PUBLIC cxx_std_17)
target_include_directories(neuraltailor_garment PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor>
)
find_package(Boost 1.74 REQUIRED)
target_link_libraries(neuraltailor_garment
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json Boost::headers
)
set_target_properties(neuraltailor_garment PROPERTIES
  OUTPUT_NAME neuraltailor_garment
  VERSION ${PROJECT_VERSION}
  SOVERSION ${NT_ABI_VERSION}
)

# Public headers only: json_io.hpp exposes nlohmann-json and stays private.
set(NT_GARMENT_PUBLIC_HEADERS
  alignment.hpp
  chart.hpp
  cutting.hpp
  process_cache.hpp
  atomic_file.hpp
  edge_loops.hpp
  errors.hpp
  geometry.hpp
  metrics.hpp
  panel_classes.hpp
  pattern.hpp
  placement.hpp
  sheet_layout.hpp
  specification.hpp
  svg.hpp
  validate.hpp
  text.hpp
  mesh_io.hpp
  mesh_sampling.hpp
  dataset.hpp
)
install(TARGETS neuraltailor_garment EXPORT neuraltailorTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
)
install(FILES ${NT_GARMENT_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor/garment)
