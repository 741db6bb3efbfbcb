# `cmake --install`: the mapfbench binary, the libraries in MAPFBENCH_INSTALL_LIBRARIES with
# their headers, the built-in components as object files, and the CMake package `mapfbench`
# (mapfbenchConfig.cmake, its version file and the exported targets), so that another project
# can `find_package(mapfbench)` and register its own planner next to the built-in ones.
#
# Exported targets (namespace mapfbench::):
#   mapfbench::framework   the MAPF model and the planner API (static library)
#   mapfbench::kernels     algorithms several planners share: PIBT, space-time A* (static)
#   mapfbench::harness     runs, sweeps, result files, generators (static library)
#   mapfbench::components  every built-in planner and component: an INTERFACE target that links
#                          their object files, so their static registrars are never dropped
#   mapfbench::<folder>    one component folder's objects (mapfbench::pibt, mapfbench::fhhf, ...)
#   mapfbench::mapfbench   the command-line binary
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The libraries a consumer links, each exported as mapfbench::<name without "mapfbench_">. A new
# library is one more name here; its PUBLIC include folders (an include/ folder of its own, not
# the repository root) are installed as they are.
set(MAPFBENCH_INSTALL_LIBRARIES
    mapfbench_framework
    mapfbench_kernels
    mapfbench_harness)

set(MAPFBENCH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mapfbench)

# Source-tree include folders are valid only in the build tree (BUILD_INTERFACE); installed
# consumers get include/ instead. With `headers`, the folders' headers are installed too.
function(mapfbench_installable_includes target headers)
  get_target_property(_dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT _dirs)
    return()
  endif()
  set(_new "")
  set(_installed FALSE)
  foreach(_d IN LISTS _dirs)
    if(_d MATCHES "^\\$<" OR NOT IS_ABSOLUTE "${_d}")
      list(APPEND _new "${_d}")
      continue()
    endif()
    file(RELATIVE_PATH _rel ${CMAKE_SOURCE_DIR} ${_d})
    file(RELATIVE_PATH _rel_bin ${CMAKE_BINARY_DIR} ${_d})
    if(_rel MATCHES "^\\.\\./" AND _rel_bin MATCHES "^\\.\\./")
      list(APPEND _new "${_d}")  # a system folder: valid everywhere
      continue()
    endif()
    list(APPEND _new "$<BUILD_INTERFACE:${_d}>")
    if(headers AND NOT _d STREQUAL CMAKE_SOURCE_DIR)
      install(DIRECTORY ${_d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
              FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
      set(_installed TRUE)
    endif()
  endforeach()
  if(_installed)
    list(APPEND _new "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  endif()
  set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_new}")
endfunction()

function(mapfbench_export_name target)
  string(REGEX REPLACE "^mapfbench_" "" _name ${target})
  set_property(TARGET ${target} PROPERTY EXPORT_NAME ${_name})
endfunction()

foreach(lib IN LISTS MAPFBENCH_INSTALL_LIBRARIES)
  mapfbench_installable_includes(${lib} TRUE)
  mapfbench_export_name(${lib})
endforeach()
install(TARGETS ${MAPFBENCH_INSTALL_LIBRARIES} EXPORT mapfbenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The built-in components (MAPFBENCH_PLANNER_COMPONENTS, filled by the component loop) as
# object files. Linking an object library adds its objects only to the target that names it,
# so mapfbench::components names them with $<TARGET_OBJECTS>, once for the build tree and once
# for an installed consumer.
add_library(mapfbench_components INTERFACE)
mapfbench_export_name(mapfbench_components)
foreach(comp IN LISTS MAPFBENCH_PLANNER_COMPONENTS)
  mapfbench_installable_includes(${comp} FALSE)
  mapfbench_export_name(${comp})
  get_target_property(_export ${comp} EXPORT_NAME)
  target_link_libraries(mapfbench_components INTERFACE
    ${comp} $<BUILD_INTERFACE:$<TARGET_OBJECTS:${comp}>>
    $<INSTALL_INTERFACE:$<TARGET_OBJECTS:mapfbench::${_export}>>)
endforeach()
install(TARGETS ${MAPFBENCH_PLANNER_COMPONENTS} mapfbench_components EXPORT mapfbenchTargets
        OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/mapfbench/objects)

# Warnings and sanitizer flags: linked privately everywhere, exported only because a static
# library lists its private dependencies for the final link (a sanitizer build needs them).
mapfbench_export_name(mapfbench_options)
install(TARGETS mapfbench_options EXPORT mapfbenchTargets)

install(TARGETS mapfbench EXPORT mapfbenchTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The cluster template, next to the binary it finds there.
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/slurm-sweep.sh DESTINATION ${CMAKE_INSTALL_BINDIR}
        RENAME mapfbench-slurm-sweep)

install(EXPORT mapfbenchTargets NAMESPACE mapfbench:: DESTINATION ${MAPFBENCH_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/mapfbenchConfig.cmake.in
  ${CMAKE_BINARY_DIR}/mapfbenchConfig.cmake INSTALL_DESTINATION ${MAPFBENCH_INSTALL_CMAKEDIR})
# 0.x: a minor release may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/mapfbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/mapfbenchConfig.cmake
              ${CMAKE_BINARY_DIR}/mapfbenchConfigVersion.cmake
        DESTINATION ${MAPFBENCH_INSTALL_CMAKEDIR})
