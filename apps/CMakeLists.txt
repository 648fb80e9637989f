# SPDX-License-Identifier: BSD-3-Clause
find_package(CLI11 2 REQUIRED)
# neuraltailor-main is the program; `neuraltailor` (launcher.cpp, no torch, no
# OpenMP) sets OpenMP's wait policy before it loads and runs it.
add_executable(neuraltailor_main main.cpp)
set_target_properties(neuraltailor_main PROPERTIES OUTPUT_NAME neuraltailor-main)
add_executable(neuraltailor launcher.cpp)
add_dependencies(neuraltailor neuraltailor_main)
target_link_libraries(neuraltailor_main PRIVATE neuraltailor_stages neuraltailor_core CLI11::CLI11)
if(TARGET neuraltailor_nn)
  target_sources(neuraltailor_main PRIVATE learn_commands.cpp)
  target_compile_definitions(neuraltailor_main PRIVATE NT_WITH_NN)
  target_link_libraries(neuraltailor_main PRIVATE neuraltailor_nn nlohmann_json::nlohmann_json)
endif()
if(TARGET neuraltailor_synth)
  target_sources(neuraltailor_main PRIVATE render_command.cpp synth_command.cpp)
  target_compile_definitions(neuraltailor_main PRIVATE NT_WITH_SYNTH)
  target_link_libraries(neuraltailor_main PRIVATE neuraltailor_synth nlohmann_json::nlohmann_json)
endif()
