# mapfbench: top-level build. Components are folders turned into OBJECT libraries (cmake/), so a
# new planner or stage is one new .cpp file and never a CMake edit.
cmake_minimum_required(VERSION 3.22)
project(mapfbench VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MAPFBENCH_WERROR "Treat warnings as errors" OFF)
set(MAPFBENCH_SANITIZE "" CACHE STRING "Sanitizer build: address|undefined|thread (empty: none)")
option(MAPFBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MAPFBENCH_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(MAPFBENCH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; adds ASan and UBSan)" OFF)
option(MAPFBENCH_BUILD_PYTHON "Build the Python bindings (python/, needs pybind11-dev)" ON)

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

# The Python extension links the static libraries and component objects into a shared module.
if(MAPFBENCH_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/MapfbenchComponents.cmake)
include(cmake/GitRevision.cmake)
include(cmake/MapfbenchPython.cmake)

# Warnings and sanitizers live on an interface target that every mapfbench target links
# privately, so nothing leaks to consumers as a PUBLIC flag.
add_library(mapfbench_options INTERFACE)
target_compile_options(mapfbench_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnon-virtual-dtor -Wconversion-null)
if(MAPFBENCH_WERROR)
  target_compile_options(mapfbench_options INTERFACE -Werror)
endif()
if(MAPFBENCH_SANITIZE)
  if(NOT MAPFBENCH_SANITIZE MATCHES "^(address|undefined|thread)$")
    message(FATAL_ERROR "MAPFBENCH_SANITIZE must be address, undefined or thread")
  endif()
  target_compile_options(mapfbench_options INTERFACE -fsanitize=${MAPFBENCH_SANITIZE}
                                                     -fno-omit-frame-pointer -g)
  target_link_options(mapfbench_options INTERFACE -fsanitize=${MAPFBENCH_SANITIZE})
endif()
# Fuzzing: everything gets libFuzzer's coverage instrumentation, AddressSanitizer and UBSan (a
# UBSan report aborts, so the fuzzer sees it); tests/fuzz/ links the fuzzers themselves.
if(MAPFBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MAPFBENCH_FUZZ needs clang and libFuzzer (Debian: clang "
                        "libclang-rt-dev): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(MAPFBENCH_SANITIZE)
    message(FATAL_ERROR "MAPFBENCH_FUZZ brings its own sanitizers; leave MAPFBENCH_SANITIZE empty")
  endif()
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
  check_cxx_source_compiles("#include <cstdint>
#include <cstddef>
extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }"
                            MAPFBENCH_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT MAPFBENCH_HAVE_LIBFUZZER)
    message(FATAL_ERROR "clang cannot link -fsanitize=fuzzer: install its runtime (Debian: "
                        "libclang-rt-dev, or libclang-rt-<version>-dev)")
  endif()
  target_compile_options(mapfbench_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                     -fno-sanitize-recover=undefined
                                                     -fno-omit-frame-pointer -g)
  target_link_options(mapfbench_options INTERFACE -fsanitize=address,undefined)
endif()

# The framework: the MAPF model and the planner API, one static library. It is all a planner or
# component may use.
file(GLOB MAPFBENCH_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/framework/src/*.cpp)
add_library(mapfbench_framework STATIC ${MAPFBENCH_FRAMEWORK_SOURCES})
target_include_directories(mapfbench_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/framework/include)
target_link_libraries(mapfbench_framework
  PUBLIC fmt::fmt yaml-cpp TBB::tbb nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE mapfbench_options)

# The kernels: algorithms several planners share (the PIBT step and priorities, space-time A*,
# reservation tables). Built on the framework alone, like the planners that use them.
file(GLOB MAPFBENCH_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernels/src/*.cpp)
add_library(mapfbench_kernels STATIC ${MAPFBENCH_KERNEL_SOURCES})
target_include_directories(mapfbench_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/kernels/include)
target_link_libraries(mapfbench_kernels PUBLIC mapfbench_framework PRIVATE mapfbench_options)
mapfbench_check_component_includes(kernels)

# The experiment harness (runs, sweeps, result files, generators): built on the framework, used by
# apps/, tests and benchmarks; never by a planner (mapfbench_check_component_includes below).
file(GLOB MAPFBENCH_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/src/*.cpp)
add_library(mapfbench_harness STATIC ${MAPFBENCH_HARNESS_SOURCES} ${MAPFBENCH_GIT_REV_SOURCE})
target_include_directories(mapfbench_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness/include)
# zlib: the deflate stream of the PNG replay images (harness/src/png.cpp).
target_link_libraries(mapfbench_harness PUBLIC mapfbench_framework PRIVATE ZLIB::ZLIB
                                        mapfbench_options)
target_compile_definitions(mapfbench_harness PRIVATE
  MAPFBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  MAPFBENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(mapfbench_harness mapfbench_git_rev)

# Components: every folder under baselines/ and planners/ (found by a glob, so a new planner in
# a new folder needs no edit here) is an OBJECT library that links the framework and the kernels
# only; its static registrars always link.
file(GLOB MAPFBENCH_COMPONENT_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/baselines/* ${CMAKE_CURRENT_SOURCE_DIR}/planners/*)
list(SORT MAPFBENCH_COMPONENT_DIRS)
foreach(dir ${MAPFBENCH_COMPONENT_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
    if(TARGET mapfbench_${name})
      message(FATAL_ERROR "two component folders are named '${name}'; rename one of them")
    endif()
    mapfbench_component_dir(mapfbench_${name} ${rel} mapfbench_kernels)
    mapfbench_check_component_includes(${rel})
    if(TARGET mapfbench_${name})
      list(APPEND MAPFBENCH_PLANNER_COMPONENTS mapfbench_${name})  # installed (cmake/)
    endif()
  endif()
endforeach()
mapfbench_component_dir(mapfbench_apps_lib apps/commands "mapfbench_harness;CLI11::CLI11")

add_executable(mapfbench apps/mapfbench.cpp)
target_link_libraries(mapfbench PRIVATE mapfbench_all_components mapfbench_harness CLI11::CLI11
                                        mapfbench_options)
set_target_properties(mapfbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# `mapfbench --version` prints the project() version above with the git revision and build type.
target_compile_definitions(mapfbench PRIVATE MAPFBENCH_VERSION="${PROJECT_VERSION}")

include(cmake/MapfbenchInstall.cmake)

if(MAPFBENCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MAPFBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MAPFBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
