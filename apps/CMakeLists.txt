add_executable(neuraltailor main.cpp)
target_link_libraries(neuraltailor PRIVATE neuraltailor_stages neuraltailor_core)
target_compile_options(neuraltailor PRIVATE -Wall -Wextra)
