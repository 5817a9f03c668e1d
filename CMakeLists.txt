cmake_minimum_required(VERSION 3.25)
project(pneumap VERSION 0.1.0 LANGUAGES CXX)

# Sample runs:
#   cmake -S . -B build && cmake --build build -j2
#   build/pneumap check studies/settle-vertical.yaml
#   build/pneumap sim studies/settle-vertical.yaml --out results/settle

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PNEUMAP_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(PNEUMAP_TESTS "Build the tests" ON)
option(PNEUMAP_BENCH "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
if(PNEUMAP_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

configure_file(engine/version.hpp.in ${CMAKE_BINARY_DIR}/generated/pneumap/version.hpp @ONLY)

add_subdirectory(engine)
add_subdirectory(db)
add_subdirectory(classifiers)
add_subdirectory(reports)
add_subdirectory(study)

file(GLOB PNEUMAP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/study/cli/*.cpp)
add_executable(pneumap ${PNEUMAP_CLI_SOURCES})
target_link_libraries(pneumap PRIVATE pneumap_study pneumap_reports CLI11::CLI11)
set_target_properties(pneumap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(PNEUMAP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PNEUMAP_BENCH)
  add_subdirectory(bench)
endif()
