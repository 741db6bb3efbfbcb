# Fuzz targets of the readers: maps, scenarios, LaCAM results, sweep configurations. Every build
# replays their corpus (corpus/<target>/) as a ctest, so each input that once crashed, hung or
# exhausted a reader stays a regression case. With -DMAPFBENCH_FUZZ=ON (clang and its libFuzzer
# runtime; the whole build then has AddressSanitizer and UBSan) they are libFuzzer binaries too:
# `cmake --build BUILD --target mapfbench_fuzzers`, then tests/fuzz/run.sh BUILD.
set(MAPFBENCH_FUZZ_TARGETS map scenario lacam sweep_config)
if(MAPFBENCH_FUZZ)
  add_custom_target(mapfbench_fuzzers)
endif()
foreach(t ${MAPFBENCH_FUZZ_TARGETS})
  if(t STREQUAL "map" OR t STREQUAL "scenario")
    set(libs mapfbench_framework)
  elseif(t STREQUAL "lacam")
    set(libs mapfbench_harness)
  else()
    set(libs mapfbench_all_components mapfbench_harness)  # expansion builds the planners
  endif()
  add_executable(mapfbench_fuzz_${t}_replay fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(mapfbench_fuzz_${t}_replay PRIVATE ${libs} mapfbench_options)
  target_compile_definitions(mapfbench_fuzz_${t}_replay PRIVATE
    MAPFBENCH_FUZZ_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
  add_test(NAME fuzz_replay_${t}
           COMMAND mapfbench_fuzz_${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  if(MAPFBENCH_FUZZ)
    add_executable(mapfbench_fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(mapfbench_fuzz_${t} PRIVATE ${libs} mapfbench_options)
    target_link_options(mapfbench_fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(mapfbench_fuzz_${t} PRIVATE
      MAPFBENCH_FUZZ_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
    add_dependencies(mapfbench_fuzzers mapfbench_fuzz_${t})
  endif()
endforeach()
