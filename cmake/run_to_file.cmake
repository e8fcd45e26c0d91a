# cmake -DPROGRAM=... -DARGS=a;b -DOUTPUT=file -P run_to_file.cmake: runs PROGRAM with ARGS and
# writes its stdout to OUTPUT; fails (and leaves no OUTPUT) when PROGRAM fails. The build's way
# to capture a program's output without a shell.
execute_process(COMMAND "${PROGRAM}" ${ARGS} OUTPUT_FILE "${OUTPUT}.tmp" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE "${OUTPUT}.tmp")
  message(FATAL_ERROR "${PROGRAM} ${ARGS} failed: ${rc}")
endif()
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
