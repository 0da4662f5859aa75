# libFuzzer targets for every untrusted input, and their short runs in the test suite:
#   scenario_fuzz   scenario files (parseScenario)
#   vehicle_fuzz    vehicle files (parseVehicleSettings)
#   autopilot_fuzz  autopilot scripts (ScriptedAutopilot::parse)
#   bindings_fuzz   input bindings files (parseInputConfig)
#   recording_fuzz  recordings (parseRecording)
#   model_fuzz      glTF models (loadModel, through a scratch file)
#   heightmap_fuzz  PNG heightmaps (loadHeightmapImage, through a scratch file)
#   simulation_fuzz a scenario and a script, built (on a small terrain) and run a few hundred
#                   steps with an Assessor: the link, faults, objectives and criteria execute
#   score_fuzz      recordings through `rcvsim score`'s scoring (scoreRecording, scoresCsv), in
#                   process, replayed when short and cheap
#   station_command_fuzz  the instructor's station's commands (parseStationCommand): what any
#                   client on the network may send
# NAME_fuzz has its seeds in corpus/NAME, its dictionary in NAME.dict and the minimised inputs
# of past findings in regressions/NAME, replayed before every run. The project is built with g++,
# which has no libFuzzer, so the fuzzers are built by a sub-build of this same source tree
# configured with clang (RCVSIM_FUZZ_INNER=ON) that builds only them and the libraries they link.
# Each gets a short run, NAME_fuzz_short (8 s), through the NAME_fuzz.cmake written here, which
# tools/fuzz runs for longer. Without clang++ and libFuzzer each short run passes after saying
# that it was skipped (a passing test, so that ctest's summary stays last).
#
# Names far beyond an input's length: the issue's 30 000-letter prop names and megabyte keys. An
# input is at most -max_len (16 KB) and a dictionary entry at most 64 bytes, so neither can hold
# one; a custom mutator could, but would replace libFuzzer's own mutations for every target. The
# text targets instead expand a two-byte repeat marker before parsing (long_names.h: "a\x7f\x80"
# is 32 769 "a"s, up to 1 MB an input), every text dictionary gets the marker entries of
# long_names.dict, and each text corpus has seeds with names of 16 KB and more written that way.
# libFuzzer then inserts, copies and moves markers as it does any dictionary entry, so a long key,
# name or value is a few mutations from any input. A target's dictionary is its NAME.dict, or the
# dictionaries fuzz_NAME_dicts lists, with long_names.dict after them (fuzz_text_targets).
option(RCVSIM_FUZZ_INNER "Internal: this tree is the clang sub-build that builds the fuzzers" OFF)

set(fuzz_names scenario vehicle autopilot bindings recording model heightmap simulation score
               station_command)
set(fuzz_text_targets scenario vehicle autopilot bindings recording model simulation score
                      station_command)
set(fuzz_scenario_library rcvsim_scenario)
set(fuzz_vehicle_library rcvsim_vehicle_settings)
set(fuzz_autopilot_library rcvsim_sim)
set(fuzz_bindings_library rcvsim_input)
set(fuzz_recording_library rcvsim_sim)
set(fuzz_model_library rcvsim_render)
set(fuzz_heightmap_library rcvsim_world)
set(fuzz_simulation_library rcvsim_sim rcvsim_scenario)
set(fuzz_score_library rcvsim_app)
set(fuzz_station_command_library rcvsim_station)
# the new targets read what two others read: their dictionaries together
set(fuzz_simulation_dicts scenario autopilot simulation)
set(fuzz_score_dicts recording scenario)

if(RCVSIM_FUZZ_INNER)
  foreach(name IN LISTS fuzz_names)
    add_executable(${name}_fuzz ${name}_fuzz.cpp)
    target_link_libraries(${name}_fuzz PRIVATE ${fuzz_${name}_library} rcvsim_warnings)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  endforeach()
  foreach(name scenario simulation)
    target_compile_definitions(${name}_fuzz PRIVATE
                               RCVSIM_FUZZ_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios"
                               RCVSIM_FUZZ_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
  endforeach()
  target_include_directories(score_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/src/app)
  return()
endif()

# clang++ with libFuzzer, checked once by building a trivial fuzz target
find_program(RCVSIM_CLANGXX NAMES clang++ clang++-14 clang++-15 clang++-16 DOC "clang++ for the fuzzer")
find_program(RCVSIM_CLANG NAMES clang clang-14 clang-15 clang-16 DOC "clang for the fuzz sub-build")
if(RCVSIM_CLANGXX AND RCVSIM_CLANG AND NOT DEFINED RCVSIM_LIBFUZZER_WORKS)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe)
  file(WRITE ${probe}.cpp
       "#include <cstddef>\n#include <cstdint>\n"
       "extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${RCVSIM_CLANGXX} -fsanitize=fuzzer,address,undefined ${probe}.cpp -o ${probe}
                  RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(probe_rc EQUAL 0)
    set(RCVSIM_LIBFUZZER_WORKS ON CACHE INTERNAL "clang++ -fsanitize=fuzzer links")
  else()
    set(RCVSIM_LIBFUZZER_WORKS OFF CACHE INTERNAL "clang++ -fsanitize=fuzzer links")
  endif()
endif()

if(NOT RCVSIM_LIBFUZZER_WORKS)
  message(STATUS "rcvsim: fuzz targets skipped: clang++ with libFuzzer not found")
  foreach(name IN LISTS fuzz_names)
    add_test(NAME ${name}_fuzz_short COMMAND ${CMAKE_COMMAND} -E echo
             "${name}_fuzz skipped: clang++ with libFuzzer not found")
  endforeach()
  return()
endif()

include(ExternalProject)
set(fuzz_build ${CMAKE_BINARY_DIR}/fuzz-build)
set(fuzz_flags "-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
list(TRANSFORM fuzz_names APPEND _fuzz OUTPUT_VARIABLE fuzz_targets)
list(TRANSFORM fuzz_targets PREPEND ${fuzz_build}/tests/fuzz/ OUTPUT_VARIABLE fuzz_binaries)
ExternalProject_Add(rcvsim_fuzzers
  SOURCE_DIR ${CMAKE_SOURCE_DIR}
  BINARY_DIR ${fuzz_build}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=RelWithDebInfo
             -DCMAKE_C_COMPILER=${RCVSIM_CLANG}
             -DCMAKE_CXX_COMPILER=${RCVSIM_CLANGXX}
             -DCMAKE_C_FLAGS=${fuzz_flags}
             -DCMAKE_CXX_FLAGS=${fuzz_flags}
             -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined
             -DRCVSIM_FUZZ_INNER=ON
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${fuzz_build} --target ${fuzz_targets}
  BUILD_BYPRODUCTS ${fuzz_binaries}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  CONFIGURE_HANDLED_BY_BUILD ON)

# the longest input each fuzzer makes, and seeds beyond its corpus (the scenario fuzzer also
# starts from the shipped scenarios and the bad-scenario examples)
set(fuzz_max_len 16384)
set(fuzz_heightmap_max_len 8192)
set(fuzz_scenario_seeds ${CMAKE_SOURCE_DIR}/scenarios/*.toml
                        ${CMAKE_SOURCE_DIR}/tests/scenarios/bad/*.toml)

foreach(name IN LISTS fuzz_names)
  set(fuzzer ${fuzz_build}/tests/fuzz/${name}_fuzz)
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/* ${fuzz_${name}_seeds})
  # the dictionary: its own (or those it lists), and the repeat marker for a text target
  set(dicts ${name})
  if(DEFINED fuzz_${name}_dicts)
    set(dicts ${fuzz_${name}_dicts})
  endif()
  if(name IN_LIST fuzz_text_targets)
    list(APPEND dicts long_names)
  endif()
  set(dict ${CMAKE_CURRENT_BINARY_DIR}/${name}.dict)
  file(WRITE ${dict} "")
  foreach(d IN LISTS dicts)
    file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${d}.dict entries)
    file(APPEND ${dict} "${entries}")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}.dict)
  endforeach()
  set(max_len ${fuzz_max_len})
  if(DEFINED fuzz_${name}_max_len)
    set(max_len ${fuzz_${name}_max_len})
  endif()
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${name}_fuzz.cmake @ONLY CONTENT [[
# Written by tests/fuzz/CMakeLists.txt: runs @name@_fuzz through run_fuzz.cmake.
#   cmake [-DSECONDS=8] [-DWORK=folder] -P @name@_fuzz.cmake
set(NAME "@name@_fuzz")
set(FUZZER "@fuzzer@")
set(SEEDS "@seeds@")
set(REGRESSIONS "@CMAKE_CURRENT_SOURCE_DIR@/regressions/@name@")
set(DICT "@dict@")
set(MAX_LEN @max_len@)
if(NOT DEFINED SECONDS)
  set(SECONDS 8)
endif()
if(NOT DEFINED WORK)
  set(WORK "@CMAKE_CURRENT_BINARY_DIR@/@name@_fuzz_short")
endif()
include("@CMAKE_CURRENT_SOURCE_DIR@/run_fuzz.cmake")
]])
  add_test(NAME ${name}_fuzz_short
           COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/${name}_fuzz.cmake)
  set_tests_properties(${name}_fuzz_short PROPERTIES TIMEOUT 120)
endforeach()
