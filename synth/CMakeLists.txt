# SPDX-License-Identifier: BSD-3-Clause
# Synthetic garments: body, garment components and types, panel meshing, cloth
# draping, scan imitation. No PCL, no torch.
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PNG REQUIRED)

# Two parts, each testable on its own: the body and the cloth simulation
# ("drape"), and the garment designs with their panel meshing and the body
# landmarks file they are sized by ("design").
file(GLOB NT_SYNTH_DRAPE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/body*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/landmarks_measure*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/collision*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/drape*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cloth*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scan*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render*.cpp)
file(GLOB NT_SYNTH_DESIGN_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/component*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/garment_type*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/panel_mesh*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/design*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dataset*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/landmarks.cpp)

set(NT_SYNTH_PARTS)
# The body garments are draped on by default: the MakeHuman body of Debian's
# assimp-testmodels, found under the system prefixes (or given with
# -DNEURALTAILOR_BODY_MODEL=FILE).
find_file(NEURALTAILOR_BODY_MODEL human.zae PATH_SUFFIXES share/assimp/models/Collada
  DOC "Default body mesh for draping (assimp-testmodels' MakeHuman body)")
if(NOT NEURALTAILOR_BODY_MODEL)
  message(FATAL_ERROR "No default body mesh: install assimp-testmodels (scripts/setup.sh does) "
                      "or configure with -DNEURALTAILOR_BODY_MODEL=/path/to/body.zae")
endif()

foreach(part drape design)
  string(TOUPPER ${part} PART)
  if(NT_SYNTH_${PART}_SOURCES)
    add_library(nt_synth_${part} OBJECT ${NT_SYNTH_${PART}_SOURCES})
    target_include_directories(nt_synth_${part} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
    target_link_libraries(nt_synth_${part}
      PUBLIC neuraltailor_garment neuraltailor_config Eigen3::Eigen CGAL::CGAL assimp::assimp embree
             nlohmann_json::nlohmann_json PNG::PNG Threads::Threads)
    target_compile_definitions(nt_synth_${part} PRIVATE NT_BODY_MODEL_DEFAULT="${NEURALTAILOR_BODY_MODEL}")
    list(APPEND NT_SYNTH_PARTS nt_synth_${part})
  endif()
endforeach()

if(NT_SYNTH_PARTS)
  # What needs both parts: a pattern meshed and draped.
  add_library(neuraltailor_synth SHARED pattern_drape.cpp)
  target_include_directories(neuraltailor_synth PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  foreach(part ${NT_SYNTH_PARTS})
    target_sources(neuraltailor_synth PRIVATE $<TARGET_OBJECTS:${part}>)
  endforeach()
  add_library(neuraltailor::synth ALIAS neuraltailor_synth)
  target_link_libraries(neuraltailor_synth PUBLIC ${NT_SYNTH_PARTS})
  set_target_properties(neuraltailor_synth PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${NT_ABI_VERSION})
endif()

# The link projections give the same bits with and without AVX-512 only if no
# multiply-add is fused (synth/drape_links.hpp).
set_source_files_properties(drape_links.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
