# SPDX-License-Identifier: BSD-3-Clause
add_executable(test_garment
  test_atomic_file.cpp
  test_chart.cpp
  test_cutting.cpp
  test_dataset.cpp
  test_edge_loops.cpp
  test_geometry.cpp
  test_metrics.cpp
  test_panel_classes.cpp
  test_placement.cpp
  test_process_cache.cpp
  test_specification.cpp
  test_svg.cpp
  test_symmetry.cpp
  test_validate.cpp
)
target_link_libraries(test_garment PRIVATE neuraltailor::garment nlohmann_json::nlohmann_json GTest::gtest_main Threads::Threads)
target_compile_definitions(test_garment PRIVATE
  NT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  NT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
gtest_discover_tests(test_garment WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
