# SPDX-License-Identifier: BSD-3-Clause
# Patterns for the cutting table: DXF-AAMA (dxflib) and tiled PDF (cairo). The pieces themselves
# (sew line, seam allowance, notches, grain line) are garment/cutting.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET GLOBAL dxflib)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo-pdf)
add_library(neuraltailor_cutting SHARED dxf.cpp pdf.cpp)
add_library(neuraltailor::cutting ALIAS neuraltailor_cutting)
target_include_directories(neuraltailor_cutting PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(neuraltailor_cutting PUBLIC neuraltailor_garment PRIVATE PkgConfig::DXFLIB PkgConfig::CAIRO)
set_target_properties(neuraltailor_cutting PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${NT_ABI_VERSION})
