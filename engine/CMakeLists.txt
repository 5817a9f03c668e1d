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
# The contact kernels: the math functions never report through errno here
# (nothing reads it), and a sqrt that might would keep the dense pair
# loop's sqrt out of vector registers (kernels_impl.hpp, steady_pairs).
# Without errno the sparse loop's body was packed into vector registers
# straight-line (SLP), which made it 8-10 % slower on a suspension
# (bench/README.md, "Two pair loops"); the dense loop is vectorised as a
# loop, which that option leaves alone.
set(PNEUMAP_KERNEL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/contact/kernels_linear.cpp
                           ${CMAKE_CURRENT_SOURCE_DIR}/contact/kernels_hertz.cpp)
set(PNEUMAP_KERNEL_OPTIONS -fno-math-errno -fno-tree-slp-vectorize)
# The pair loop gathers each pair's two particles: on this project's
# AVX-512 machine its 4-lane form ran 3.9 ns a pair and the 8-lane 4.7
# (bench/README.md, "The pair loop in vector registers, tried").
if(PNEUMAP_NATIVE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  list(APPEND PNEUMAP_KERNEL_OPTIONS -mprefer-vector-width=256)
endif()
set_source_files_properties(${PNEUMAP_KERNEL_SOURCES} PROPERTIES COMPILE_OPTIONS "${PNEUMAP_KERNEL_OPTIONS}")
