# SPDX-License-Identifier: BSD-3-Clause
# The networks (LibTorch): EdgeConv encoder, SparseMax attention, panel LSTM
# decoder, LSTM baseline, stitch MLP, pattern <-> tensor conversion, losses and
# model files. Torch appears in nn/ headers only; nothing outside nn/ and
# stages/nn/ includes them.
add_library(neuraltailor_nn SHARED
  edge_conv.cpp
  losses.cpp
  model_file.cpp
  models.cpp
  modules.cpp
  pattern_tensor.cpp
  sparsemax.cpp
  standardization.cpp
  threads.cpp
)
add_library(neuraltailor::nn ALIAS neuraltailor_nn)

target_compile_features(neuraltailor_nn PUBLIC cxx_std_17)
target_include_directories(neuraltailor_nn PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/neuraltailor>
)
target_link_libraries(neuraltailor_nn
  PUBLIC ${TORCH_LIBRARIES} neuraltailor::garment
  PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
)
# at::parallel_for is a header template: compiled without OpenMP it runs its
# whole range on the calling thread, whatever at::set_num_threads says, so the
# concurrent blocks of nn/threads.hpp and the neighbour search would use one
# core. LibTorch's own kernels run on GNU libgomp, so only GCC's OpenMP (the
# same runtime) is used; another compiler (clang, in the sanitized build,
# would bring LLVM's libomp beside it) builds the serial path.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  find_package(OpenMP COMPONENTS CXX)
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(neuraltailor_nn PRIVATE OpenMP::OpenMP_CXX)
else()
  message(STATUS "neuraltailor: nn/ without OpenMP (${CMAKE_CXX_COMPILER_ID}): batch-1 inference on one core")
endif()
set_target_properties(neuraltailor_nn PROPERTIES
  OUTPUT_NAME neuraltailor_nn
  VERSION ${PROJECT_VERSION}
  SOVERSION ${NT_ABI_VERSION}
)

# Training, prediction, stitch inference and evaluation.
target_sources(neuraltailor_nn PRIVATE
  distributed.cpp evaluate.cpp loss_log.cpp point_placement.cpp predict.cpp shape_model.cpp stitch_model.cpp
  train_shape.cpp train_stitch.cpp training_data.cpp)
