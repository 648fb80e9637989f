# SPDX-License-Identifier: BSD-3-Clause
# Plugins are built exactly as an outside author builds them (see docs/PLUGINS.md).
include(${PROJECT_SOURCE_DIR}/cmake/NeuraltailorPlugin.cmake)
set(NEURALTAILOR_CORE_VERSION ${PROJECT_VERSION})
set(NT_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins CACHE INTERNAL "where in-tree plugins are built")

neuraltailor_add_stage_plugin(crop_box SOURCES crop_box/crop_box.cpp OUTPUT_DIRECTORY ${NT_PLUGIN_DIR})
target_include_directories(neuraltailor_stage_crop_box SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(neuraltailor_stage_crop_box PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(neuraltailor_stage_crop_box PRIVATE ${PCL_LIBRARIES})
