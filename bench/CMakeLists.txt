# Benchmarks are `pneumap sim` runs of the scenes in this folder (see
# bench/README.md); Google Benchmark programs go here when a kernel needs one.

# gas_step: the gas solver's step and its pressure-correction candidates
# (built only where Google Benchmark is installed: libbenchmark-dev).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(gas_step gas_step.cpp)
  target_link_libraries(gas_step PRIVATE pneumap_engine benchmark::benchmark)
  # GCC 12 flags _mm512_undefined_pd inside Eigen's AVX-512 reductions
  # (the conjugate-gradient candidate) as maybe-uninitialised: a false
  # positive in a system header, silenced here only.
  target_compile_options(gas_step PRIVATE -Wno-maybe-uninitialized)
  # contact_kernels: the pair kernel's cost per listed pair for each set of terms and law.
  add_executable(contact_kernels contact_kernels.cpp)
  target_link_libraries(contact_kernels PRIVATE pneumap_study benchmark::benchmark)
  target_compile_definitions(contact_kernels PRIVATE PNEUMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # classify_frame: the classifier's statistics of one frame, on generated frames.
  add_executable(classify_frame classify_frame.cpp)
  target_include_directories(classify_frame PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(classify_frame PRIVATE pneumap_classifiers benchmark::benchmark)
endif()
