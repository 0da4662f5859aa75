# A libFuzzer target for the scenario loader (parseScenario) and its short run, the
# scenario_fuzz_short test. The project is built with g++, which has no libFuzzer, so the fuzzer is
# built by a sub-build of this same source tree configured with clang (RCVSIM_FUZZ_INNER=ON) that
# builds only the fuzz target and the libraries it links. Without clang++ and libFuzzer the test
# passes after saying that it was skipped (a passing test, so that ctest's summary stays last).
option(RCVSIM_FUZZ_INNER "Internal: this tree is the clang sub-build that builds the fuzzer" OFF)

if(RCVSIM_FUZZ_INNER)
  add_executable(scenario_fuzz scenario_fuzz.cpp)
  target_link_libraries(scenario_fuzz PRIVATE rcvsim_scenario rcvsim_warnings)
  target_compile_definitions(scenario_fuzz PRIVATE
                             RCVSIM_FUZZ_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios"
                             RCVSIM_FUZZ_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
  target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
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
  message(STATUS "rcvsim: fuzz target skipped: clang++ with libFuzzer not found")
  add_test(NAME scenario_fuzz_short
           COMMAND ${CMAKE_COMMAND} -E echo "fuzz target skipped: clang++ with libFuzzer not found")
  return()
endif()

include(ExternalProject)
set(fuzz_build ${CMAKE_BINARY_DIR}/fuzz-build)
set(fuzz_flags "-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
ExternalProject_Add(scenario_fuzz_build
  SOURCE_DIR ${CMAKE_SOURCE_DIR}
  BINARY_DIR ${fuzz_build}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=RelWithDebInfo
             -DCMAKE_C_COMPILER=${RCVSIM_CLANG}
             -DCMAKE_CXX_COMPILER=${RCVSIM_CLANGXX}
             -DCMAKE_C_FLAGS=${fuzz_flags}
             -DCMAKE_CXX_FLAGS=${fuzz_flags}
             -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined
             -DRCVSIM_FUZZ_INNER=ON
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${fuzz_build} --target scenario_fuzz
  BUILD_BYPRODUCTS ${fuzz_build}/tests/fuzz/scenario_fuzz
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  CONFIGURE_HANDLED_BY_BUILD ON)

# 20 s of fuzzing from the seed corpus, the shipped scenarios and the bad-scenario examples, in a
# scratch copy so that nothing checked in is changed; a crash, hang, leak or UB fails it
add_test(NAME scenario_fuzz_short
         COMMAND ${CMAKE_COMMAND}
                 -DFUZZER=${fuzz_build}/tests/fuzz/scenario_fuzz
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/scenario_fuzz_short
                 -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus
                 -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict
                 -DSOURCE=${CMAKE_SOURCE_DIR}
                 -DSECONDS=20
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
set_tests_properties(scenario_fuzz_short PROPERTIES TIMEOUT 180)
