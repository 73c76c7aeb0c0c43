cmake_minimum_required(VERSION 3.25)
project(foid VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FOID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOID_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FOID_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FOID_BUILD_FUZZERS "Build the libFuzzer targets (clang; tests/run_fuzzers.sh)" OFF)
# The Python package `foid` (python/, docs/python.md). On with the tests, so CI runs its pytest
# suite; off under the sanitizers (an ASan extension module needs libasan preloaded into the
# interpreter) and in the fuzz build.
if(FOID_BUILD_TESTS AND NOT FOID_SANITIZE AND NOT FOID_BUILD_FUZZERS)
  set(foid_python_default ON)
else()
  set(foid_python_default OFF)
endif()
option(FOID_BUILD_PYTHON "Build the Python package foid (pybind11; docs/python.md)" ${foid_python_default})
if(FOID_BUILD_PYTHON)
  # The extension module is a shared object that links the static stages: their code must be
  # position-independent (-fPIC, not the executables' default -fPIE).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# A unity build (-DCMAKE_UNITY_BUILD=ON, the Docker image's) pastes several .cc files into one
# translation unit, so a pimpl whose Impl holds a type of its own file's anonymous namespace
# (proto/request_server.cc) becomes a class of an included file with an internal-linkage
# member, which GCC reports as -Wsubobject-linkage; each file on its own is well-formed. The
# larger units also inline std::string's replace deeply enough for GCC 12's -Wrestrict false
# positive in char_traits.h (GCC bug 105329), five times in a Release build.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-subobject-linkage> $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
# Most of the 124 executables (109 of them tests) are test programs linked against the same
# static stages, and GNU ld spends most of a build's link time on their debug information:
# relinking the whole tree took 289 s with ld.bfd and 113 s with lld on 2 cores (README
# "Building"). lld is
# Debian's `lld` package (.ci/install_dependencies.sh); without it the default linker is used.
option(FOID_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(FOID_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" FOID_LINKER_ACCEPTS_LLD)
  if(FOID_LINKER_ACCEPTS_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
if(FOID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FOID_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FOID_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(SQLite3 REQUIRED)
# Stored result documents are zstd frames (server/store/document_codec.h); Debian libzstd-dev.
find_package(zstd REQUIRED)

add_subdirectory(core)
add_subdirectory(proto)
add_subdirectory(server)
add_subdirectory(client)
if(FOID_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(FOID_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FOID_BUILD_FUZZERS)
  include(tests/fuzzers.cmake)
endif()
if(FOID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
