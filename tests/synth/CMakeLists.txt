# SPDX-License-Identifier: BSD-3-Clause
# One test program per part of synth/, so that each builds on its own.
foreach(part drape design)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_${part}_*.cpp)
  if(sources AND TARGET nt_synth_${part})
    add_executable(test_synth_${part} ${sources})
    target_link_libraries(test_synth_${part} PRIVATE nt_synth_${part} GTest::gtest_main)
    target_compile_definitions(test_synth_${part} PRIVATE
      NT_TEST_DATA_DIR="${NT_TEST_DATA_DIR}" NT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(test_synth_${part} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
# The body's measured landmarks are written in the design part's landmarks file format.
if(TARGET test_synth_drape AND TARGET nt_synth_design)
  target_link_libraries(test_synth_drape PRIVATE nt_synth_design)
endif()

# Real garment designs draped on the body: both parts together.
file(GLOB garment_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_garments_*.cpp)
if(garment_sources AND TARGET nt_synth_drape AND TARGET nt_synth_design)
  add_executable(test_synth_garments ${garment_sources})
  target_link_libraries(test_synth_garments PRIVATE nt_synth_drape nt_synth_design GTest::gtest_main)
  target_compile_definitions(test_synth_garments PRIVATE
    NT_TEST_DATA_DIR="${NT_TEST_DATA_DIR}" NT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_synth_garments DISCOVERY_TIMEOUT 60)
endif()
