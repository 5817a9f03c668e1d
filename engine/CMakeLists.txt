file(GLOB_RECURSE PNEUMAP_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pneumap_engine STATIC ${PNEUMAP_ENGINE_SOURCES})
target_include_directories(pneumap_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(pneumap_engine PUBLIC Eigen3::Eigen)
# `#pragma omp simd` lets a loop with a sum vectorise (the sum then adds in
# lanes: a fixed order, the same on every run); no OpenMP runtime.
target_compile_options(pneumap_engine PRIVATE -fopenmp-simd)
