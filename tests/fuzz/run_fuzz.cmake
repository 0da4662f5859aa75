# Runs the scenario fuzzer for SECONDS on a scratch copy of the seed corpus.
#   cmake -DFUZZER=... -DWORK=... -DSEEDS=... -DDICT=... -DSOURCE=... -DSECONDS=20 -P run_fuzz.cmake
if(NOT EXISTS "${FUZZER}")
  message(FATAL_ERROR "fuzzer not built: ${FUZZER}")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/corpus" "${WORK}/artifacts")
file(GLOB seeds "${SEEDS}/*" "${SOURCE}/scenarios/*.toml" "${SOURCE}/tests/scenarios/bad/*.toml")
file(COPY ${seeds} DESTINATION "${WORK}/corpus")
execute_process(COMMAND "${FUZZER}" "${WORK}/corpus" -dict=${DICT} -max_total_time=${SECONDS}
                        -timeout=5 -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1
                        -artifact_prefix=${WORK}/artifacts/
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(GLOB found "${WORK}/artifacts/*")
  message(FATAL_ERROR "scenario fuzzer failed (exit ${rc}); input kept in: ${found}\n"
                      "reproduce with: ${FUZZER} <input>")
endif()
