# SPDX-License-Identifier: BSD-3-Clause
# neuraltailor_add_stage_plugin(<name> SOURCES <files...> [OUTPUT_DIRECTORY <dir>])
#
# Builds libneuraltailor_stage_<name>.so, a module the neuraltailor command loads
# from a config's `plugins:` entry or NEURALTAILOR_PLUGIN_PATH. The target is
# neuraltailor_stage_<name>; link further libraries to it as usual.
include_guard(GLOBAL)
set(_NT_PLUGIN_TEMPLATE_DIR "${CMAKE_CURRENT_LIST_DIR}")

function(neuraltailor_add_stage_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "neuraltailor_add_stage_plugin(${name}): no SOURCES given")
  endif()
  if(NOT TARGET neuraltailor::core)
    message(FATAL_ERROR "neuraltailor_add_stage_plugin(${name}): find_package(neuraltailor) first")
  endif()
  set(target neuraltailor_stage_${name})
  set(abi_source "${CMAKE_CURRENT_BINARY_DIR}/${target}_abi.cpp")
  if(NOT NEURALTAILOR_CORE_VERSION)
    set(NEURALTAILOR_CORE_VERSION "${neuraltailor_VERSION}")
  endif()
  file(WRITE "${abi_source}.in"
    "#include \"pipeline/plugin_abi.hpp\"\nNT_DEFINE_PLUGIN_ABI(\"${NEURALTAILOR_CORE_VERSION}\")\n")
  configure_file("${abi_source}.in" "${abi_source}" COPYONLY)
  add_library(${target} MODULE ${ARG_SOURCES} "${abi_source}")
  target_link_libraries(${target} PRIVATE neuraltailor::core)
  set_target_properties(${target} PROPERTIES PREFIX "lib" CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  endif()
endfunction()
