# nhmd: a verification-focused reference implementation of hybrid mesh insertion
# (Ebeida, Mestreau, Zhang, Dey). See README.md.
cmake_minimum_required(VERSION 3.25)
project(nhmd VERSION 0.1.0 LANGUAGES CXX)

option(NHMD_BUILD_TESTS      "Build the unit and property tests"             ON)
option(NHMD_BUILD_REFERENCE  "Build the CGAL/TetGen/OpenMesh oracles"        ON)
option(NHMD_BUILD_BENCH      "Build the Google Benchmark programs"           OFF)
option(NHMD_BUILD_FUZZERS    "Build the libFuzzer targets (clang only)"      OFF)
option(NHMD_SANITIZE         "Build with AddressSanitizer + UBSan"           OFF)
option(NHMD_INDEX64          "Use 64-bit indices instead of 32-bit"          OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra)
if(NHMD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Fuzzers (fuzz/README.md): every TU gets libFuzzer's coverage and ASan+UBSan; the fuzz
# targets alone link the engine. OSS-Fuzz's build.sh passes its own flags in CFLAGS/CXXFLAGS
# and sets NHMD_FUZZ_FLAGS_FROM_ENV=ON so that they are not added twice.
option(NHMD_FUZZ_FLAGS_FROM_ENV "With NHMD_BUILD_FUZZERS: take the sanitizer flags from CXXFLAGS" OFF)
if(NHMD_BUILD_FUZZERS AND NOT NHMD_FUZZ_FLAGS_FROM_ENV)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NHMD_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)

add_subdirectory(src)
if(NHMD_BUILD_REFERENCE)
  add_subdirectory(reference)
endif()
add_subdirectory(generators)
add_subdirectory(src/cli)
include(cmake/install.cmake)

if(NHMD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(corpus)
endif()
if(NHMD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The fuzz targets: libFuzzer programs with NHMD_BUILD_FUZZERS, else standalone drivers that
# CTest runs over the seeds and regressions (label fuzz).
if(NHMD_BUILD_FUZZERS OR NHMD_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
