# The GoogleTest suite: every tests/**/*.cpp, one executable, each test its own ctest entry.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE MAPFBENCH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# tests/consumer/ is a project of its own, built against an installed mapfbench (below).
list(FILTER MAPFBENCH_TEST_SOURCES EXCLUDE REGEX "/tests/consumer/")
# tests/fuzz/ has its own targets (libFuzzer, or a corpus replay without it), below.
list(FILTER MAPFBENCH_TEST_SOURCES EXCLUDE REGEX "/tests/fuzz/")
add_executable(mapfbench_tests ${MAPFBENCH_TEST_SOURCES})
find_package(ZLIB REQUIRED)  # the replay test decodes the PNGs it encodes
target_link_libraries(mapfbench_tests PRIVATE mapfbench_all_components mapfbench_harness GTest::gtest
                                              GTest::gtest_main ZLIB::ZLIB mapfbench_options)
target_include_directories(mapfbench_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(mapfbench_tests PRIVATE
  MAPFBENCH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MAPFBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  MAPFBENCH_BINARY="$<TARGET_FILE:mapfbench>")
add_dependencies(mapfbench_tests mapfbench)
gtest_discover_tests(mapfbench_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "MAPFBENCH_BINARY=$<TARGET_FILE:mapfbench>")

# Python tests of the analysis (tests/analysis/test_*.py, stdlib unittest, one ctest entry per
# file; the figure tests need matplotlib and skip without it), run by the interpreter
# cmake/MapfbenchPython.cmake chose on the package in python/, without the compiled extension.
file(GLOB MAPFBENCH_ANALYSIS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_*.py)
foreach(test ${MAPFBENCH_ANALYSIS_TESTS})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME analysis_${name} COMMAND ${Python3_EXECUTABLE} -m unittest tests.analysis.${name}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(analysis_${name} PROPERTIES ENVIRONMENT "MPLBACKEND=Agg")
endforeach()

# Python tests of the bindings (tests/python/test_*.py, one ctest entry per file) on the package
# staged in <build>/python, for the same interpreter the extension was built for.
if(TARGET mapfbench_python)
  set(_python_env "PYTHONPATH=${MAPFBENCH_PYTHON_STAGE}" "MAPFBENCH_BINARY=$<TARGET_FILE:mapfbench>"
                  "MPLBACKEND=Agg")
  set(_python_tests ON)
  if(MAPFBENCH_SANITIZE MATCHES "^(address|undefined)$")
    # An instrumented extension in an uninstrumented interpreter: the sanitizer runtime must be
    # loaded first. The interpreter's own allocations are not ours to report as leaks.
    set(_lib asan)
    if(MAPFBENCH_SANITIZE STREQUAL "undefined")
      set(_lib ubsan)
    endif()
    # libstdc++ too: the runtime's __cxa_throw interceptor needs the real one present when it
    # starts, which a python3 that does not link libstdc++ would otherwise load only later.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${_lib}.so
                    OUTPUT_VARIABLE _runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE _stdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND _python_env "LD_PRELOAD=${_runtime}:${_stdcxx}" "ASAN_OPTIONS=detect_leaks=0")
  elseif(MAPFBENCH_SANITIZE)
    message(STATUS "The Python binding tests do not run under -DMAPFBENCH_SANITIZE=${MAPFBENCH_SANITIZE}")
    set(_python_tests OFF)
  endif()
  file(GLOB MAPFBENCH_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test ${MAPFBENCH_PYTHON_TESTS})
    get_filename_component(name ${test} NAME_WE)
    if(_python_tests)
      add_test(NAME python_${name} COMMAND ${Python3_EXECUTABLE} -m unittest tests.python.${name}
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${_python_env}")
    endif()
  endforeach()
endif()
# Shell-level tests (scripts in tests/scripts/*.sh), each one ctest entry; their Python helpers
# use the same interpreter ($MAPFBENCH_PYTHON).
file(GLOB MAPFBENCH_SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.sh)
foreach(script ${MAPFBENCH_SCRIPT_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME script_${name} COMMAND bash ${script} $<TARGET_FILE:mapfbench>
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # Exit 77: the script cannot run here and says why (e.g. no Chromium for the replay's browser
  # test, no root for a tmpfs): skipped.
  set_tests_properties(script_${name} PROPERTIES ENVIRONMENT "MAPFBENCH_PYTHON=${Python3_EXECUTABLE}"
                       SKIP_RETURN_CODE 77)
endforeach()

# An installed mapfbench used by another project: install into a temporary prefix, build
# tests/consumer against it alone, run its planner and the built-in ones.
add_test(NAME install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# scripts/slurm-sweep.sh on a real one-node Slurm (scripts/slurm-local.sh); skipped (exit 77)
# only where Slurm cannot be installed. Serial: the cluster's node is this machine's CPUs.
add_test(NAME slurm_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:mapfbench>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 900
                     ENVIRONMENT "MAPFBENCH_PYTHON=${Python3_EXECUTABLE}")

# The fuzz targets' corpus replays (and, with MAPFBENCH_FUZZ, the libFuzzer binaries).
add_subdirectory(fuzz)
