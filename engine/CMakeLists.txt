file(GLOB_RECURSE PNEUMAP_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pneumap_engine STATIC ${PNEUMAP_ENGINE_SOURCES})
target_include_directories(pneumap_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(pneumap_engine PUBLIC Eigen3::Eigen)
# OpenMP: `sim --threads N` runs one case's loops on N threads; with one
# (the default) no parallel region is entered. `#pragma omp simd` lets a
# loop with a sum vectorise (the sum then adds in lanes: a fixed order, the
# same on every run).
find_package(OpenMP REQUIRED)
target_link_libraries(pneumap_engine PUBLIC OpenMP::OpenMP_CXX)
