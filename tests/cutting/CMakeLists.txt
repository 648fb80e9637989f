# SPDX-License-Identifier: BSD-3-Clause
# Debian's python3 with python3-ezdxf reads the DXF files back, independently of dxflib.
find_program(NT_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_executable(test_cutting_files test_dxf.cpp test_pdf.cpp)
target_link_libraries(test_cutting_files PRIVATE neuraltailor_cutting PkgConfig::DXFLIB nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(test_cutting_files PRIVATE
  NT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  NT_PYTHON="${NT_DEBIAN_PYTHON}"
  NT_READ_DXF="${CMAKE_CURRENT_SOURCE_DIR}/read_dxf.py")
gtest_discover_tests(test_cutting_files WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
