# Runs rcvsim-bench proving-ground twice and fails unless both runs pass the vehicle's claims and
# write the same JSON, byte for byte.
file(MAKE_DIRECTORY ${OUT})
foreach(run first second)
  execute_process(COMMAND ${BENCH} proving-ground --json ${OUT}/${run}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "proving-ground exited ${rc}:\n${out}")
  endif()
endforeach()
file(READ ${OUT}/first.json first)
file(READ ${OUT}/second.json second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "the data sheet differs between two runs:\n${first}\n---\n${second}")
endif()
message(STATUS "${out}")
