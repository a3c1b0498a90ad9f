cmake_minimum_required(VERSION 3.25)
# C is enabled because ITK's HDF5 and VTK's MPI targets need it.
project(FlowLens VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(FLOWLENS_BUILD_TESTS "Build the tests" ON)
option(FLOWLENS_BUILD_BENCH "Build the benchmarks" ON)
option(FLOWLENS_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(FLOWLENS_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLOWLENS_BUILD_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++), not "
                        "${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Instrument every library for coverage and sanitizers; fuzz/ links libFuzzer's main.
  set(FLOWLENS_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined
                          -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${FLOWLENS_FUZZ_FLAGS}>")
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FlowLensModule)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(modules/core)
add_subdirectory(modules/phantom)
add_subdirectory(modules/io)
add_subdirectory(modules/preprocess)
add_subdirectory(modules/analysis)
add_subdirectory(modules/segment)
add_subdirectory(modules/dicom)
add_subdirectory(modules/render)
add_subdirectory(modules/pipeline)
add_subdirectory(app/cli)
add_subdirectory(app/flowlens)

flowlens_check_module_dependencies()

if(FLOWLENS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLOWLENS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FLOWLENS_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
