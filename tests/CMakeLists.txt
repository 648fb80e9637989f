# SPDX-License-Identifier: BSD-3-Clause
set(NT_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)

add_subdirectory(garment)
add_subdirectory(cutting)
if(TARGET neuraltailor_nn AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/nn/CMakeLists.txt)
  add_subdirectory(nn)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/synth/CMakeLists.txt AND NEURALTAILOR_WITH_SYNTH)
  add_subdirectory(synth)
endif()

if(NOT NEURALTAILOR_WITH_PCL)
  return()
endif()

function(nt_add_test name)
  cmake_parse_arguments(ARG "PCL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE neuraltailor_stages neuraltailor_scan neuraltailor_core GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    NT_TEST_DATA_DIR="${NT_TEST_DATA_DIR}"
    NT_PLUGIN_DIR="${NT_PLUGIN_DIR}"
    NT_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins"
    NT_EXECUTABLE="$<TARGET_FILE:neuraltailor>"
    NT_VERSION_TEXT="${PROJECT_VERSION}")
  if(ARG_PCL)
    target_include_directories(${name} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${PCL_LIBRARIES})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# Plugins the loader must refuse: one without the ABI symbols, one built for another ABI.
add_library(nt_test_no_abi MODULE plugins/no_abi.cpp)
target_link_libraries(nt_test_no_abi PRIVATE neuraltailor::core)
set_target_properties(nt_test_no_abi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(nt_test_wrong_abi MODULE plugins/wrong_abi.cpp)
target_link_libraries(nt_test_wrong_abi PRIVATE neuraltailor::core)
set_target_properties(nt_test_wrong_abi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)

nt_add_test(test_pipeline SOURCES
  pipeline/test_params.cpp
  pipeline/test_config_errors.cpp
  pipeline/test_registry.cpp
  pipeline/test_runner.cpp
  pipeline/fake_stages.cpp)
add_dependencies(test_pipeline nt_test_no_abi nt_test_wrong_abi neuraltailor_stage_crop_box)

# The scan library: readers, samplers, Chamfer distance.
nt_add_test(test_scan PCL SOURCES
  scan/test_scan_io.cpp
  scan/test_sampling.cpp)

nt_add_test(test_stages PCL SOURCES
  stages/test_align.cpp
  stages/test_stages.cpp)
add_dependencies(test_stages neuraltailor_stage_crop_box)

if(TARGET neuraltailor_synth)
  # The stages over the generator and the cloth simulator.
  nt_add_test(test_synth_stages PCL SOURCES stages/test_fallback.cpp stages/test_refit.cpp stages/test_synth_stages.cpp
              LIBS neuraltailor_synth)
endif()

if(TARGET neuraltailor_nn)
  # The nn stages that need no shipped model.
  nt_add_test(test_nn_stages PCL SOURCES stages/test_place_by_points.cpp LIBS neuraltailor_nn)
endif()

nt_add_test(test_command SOURCES command/test_command.cpp)
add_dependencies(test_command neuraltailor neuraltailor_stage_crop_box)

# An outside author's plugin, built against the installed tree.
add_test(NAME plugin_out_of_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_project/check.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out_of_tree ${NT_TEST_DATA_DIR})
set_tests_properties(plugin_out_of_tree PROPERTIES TIMEOUT 600)

if(TARGET neuraltailor_synth)
  # A tiny synthetic dataset, one garment per type (the fixture later tests train on).
  add_test(NAME synth_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/command/synth_smoke.sh
    $<TARGET_FILE:neuraltailor> ${CMAKE_CURRENT_BINARY_DIR}/synth_smoke ${PROJECT_SOURCE_DIR})
  set_tests_properties(synth_smoke PROPERTIES TIMEOUT 900 FIXTURES_SETUP tiny_dataset)
  if(TARGET neuraltailor_nn)
    add_test(NAME train_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/command/train_smoke.sh
      $<TARGET_FILE:neuraltailor> ${CMAKE_CURRENT_BINARY_DIR}/train_smoke ${PROJECT_SOURCE_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/synth_smoke/a)
    set_tests_properties(train_smoke PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED tiny_dataset)
  endif()
endif()
if(TARGET neuraltailor_nn)
  # The shipped models on the shipped examples through configs/neuraltailor.yaml
  # (with the fit check), and through the networks alone.
  add_test(NAME examples_e2e COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/command/examples_e2e.sh
    $<TARGET_FILE:neuraltailor> ${CMAKE_CURRENT_BINARY_DIR}/examples_e2e ${PROJECT_SOURCE_DIR})
  set_tests_properties(examples_e2e PROPERTIES TIMEOUT 600)
  add_test(NAME examples_e2e_fast COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/command/examples_e2e.sh
    $<TARGET_FILE:neuraltailor> ${CMAKE_CURRENT_BINARY_DIR}/examples_e2e_fast ${PROJECT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/configs/neuraltailor_fast.yaml)
  set_tests_properties(examples_e2e_fast PROPERTIES TIMEOUT 600)
  add_test(NAME fault_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/command/fault_resume.sh
    $<TARGET_FILE:neuraltailor> ${CMAKE_CURRENT_BINARY_DIR}/fault_resume ${PROJECT_SOURCE_DIR})
  set_tests_properties(fault_resume PROPERTIES TIMEOUT 600)
endif()
