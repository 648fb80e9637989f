# SPDX-License-Identifier: BSD-3-Clause
# Installation: libraries, the command, headers, and a CMake package with which
# outside authors build plugins (find_package(neuraltailor) +
# neuraltailor_add_stage_plugin).
include(CMakePackageConfigHelpers)

set_target_properties(neuraltailor_core PROPERTIES EXPORT_NAME core)
set_target_properties(neuraltailor_garment PROPERTIES EXPORT_NAME garment)
set_target_properties(neuraltailor_config PROPERTIES EXPORT_NAME config)

install(TARGETS neuraltailor_config neuraltailor_core EXPORT neuraltailorTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The command's own libraries: installed for it, not exported (plugins need only the core).
install(TARGETS neuraltailor_stages LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(lib neuraltailor_scan neuraltailor_cutting neuraltailor_synth neuraltailor_nn)
  if(TARGET ${lib})
    install(TARGETS ${lib} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
endforeach()
# The command: the launcher and the program it starts, side by side.
install(TARGETS neuraltailor neuraltailor_main RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS neuraltailor_stage_crop_box LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/neuraltailor/plugins)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/pipeline/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor/pipeline
  FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/scan/cloud.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor/scan)
install(FILES ${PROJECT_BINARY_DIR}/pipeline/include/pipeline/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor/pipeline)

set(NT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/neuraltailor)
install(EXPORT neuraltailorTargets NAMESPACE neuraltailor:: DESTINATION ${NT_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/neuraltailorConfig.cmake.in
  ${PROJECT_BINARY_DIR}/neuraltailorConfig.cmake INSTALL_DESTINATION ${NT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/neuraltailorConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/neuraltailorConfig.cmake ${PROJECT_BINARY_DIR}/neuraltailorConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/NeuraltailorPlugin.cmake DESTINATION ${NT_CMAKE_DIR})
