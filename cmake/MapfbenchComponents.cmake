# Turns a folder of component sources into an OBJECT library. OBJECT libraries are linked as
# object files, not archive members, so a component's static registrar is never dropped by the
# linker. Sources are globbed (CONFIGURE_DEPENDS): adding a component is adding one file.
add_library(mapfbench_all_components INTERFACE)

# mapfbench_component_dir(target dir libs): `libs` is what the folder's code may link.
function(mapfbench_component_dir target dir libs)
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT _sources)
    return()
  endif()
  add_library(${target} OBJECT ${_sources})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${libs} PRIVATE mapfbench_options)
  target_link_libraries(mapfbench_all_components INTERFACE ${target} $<TARGET_OBJECTS:${target}>)
endfunction()

# Planners, baselines and kernels build on the framework (and the kernels) alone: the harness
# header folder is not on their include path, and this check (re-run whenever a source changes)
# refuses a path around it.
function(mapfbench_check_component_includes dir)
  file(GLOB_RECURSE _files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.hpp)
  foreach(f ${_files})
    file(STRINGS ${f} _bad REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](.*/)?harness/")
    if(_bad)
      file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR} ${f})
      message(FATAL_ERROR "${_rel} includes the experiment harness (${_bad}); planners, "
                          "baselines and kernels may use only framework/ and kernels/")
    endif()
  endforeach()
endfunction()
