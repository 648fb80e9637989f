# SPDX-License-Identifier: BSD-3-Clause
add_executable(test_nn
  test_modules.cpp
  test_pattern_tensor.cpp
  test_losses.cpp
  test_model_file.cpp
  test_training.cpp
  test_outfits.cpp
  test_parts.cpp
  test_point_placement.cpp
)
target_link_libraries(test_nn PRIVATE neuraltailor_nn GTest::gtest_main)
target_compile_definitions(test_nn PRIVATE NT_TEST_DATA_DIR="${NT_TEST_DATA_DIR}")
gtest_discover_tests(test_nn WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 120)
target_sources(test_nn PRIVATE test_trainer.cpp test_data_parallel.cpp)
