# The Python bindings: the extension `mapfbench._core` (pybind11, built for the interpreter
# cmake/MapfbenchPython.cmake chose) and the package staged in the build folder,
# <build>/python/mapfbench: the sources of python/mapfbench, the extension, and the CLI as
# mapfbench/_bin/mapfbench (`python3 -m mapfbench` runs it). The Python tests import the staged
# package; setup.py (`pip install .`) builds this target and installs what it staged.
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python bindings need pybind11 (Debian: pybind11-dev python3-pybind11); "
                      "install it, or configure with -DMAPFBENCH_BUILD_PYTHON=OFF")
endif()

set(MAPFBENCH_PYTHON_STAGE ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "the staged Python package")

file(GLOB MAPFBENCH_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimization of the module (the libraries it links are not LTO).
pybind11_add_module(mapfbench_python MODULE NO_EXTRAS ${MAPFBENCH_PYTHON_SOURCES})
set_target_properties(mapfbench_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${MAPFBENCH_PYTHON_STAGE}/mapfbench)
target_link_libraries(mapfbench_python PRIVATE mapfbench_all_components mapfbench_harness
                                               mapfbench_options)
target_include_directories(mapfbench_python PRIVATE ${CMAKE_SOURCE_DIR})

file(GLOB_RECURSE _py_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/mapfbench/*.py)
set(_staged)
foreach(f ${_py_files})
  add_custom_command(OUTPUT ${MAPFBENCH_PYTHON_STAGE}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${f}
                             ${MAPFBENCH_PYTHON_STAGE}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f} VERBATIM)
  list(APPEND _staged ${MAPFBENCH_PYTHON_STAGE}/${f})
endforeach()
set(_cli ${MAPFBENCH_PYTHON_STAGE}/mapfbench/_bin/mapfbench)
add_custom_command(OUTPUT ${_cli}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${MAPFBENCH_PYTHON_STAGE}/mapfbench/_bin
                   COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mapfbench> ${_cli}
                   DEPENDS mapfbench VERBATIM)
add_custom_target(mapfbench_python_package ALL DEPENDS ${_staged} ${_cli} mapfbench_python)
