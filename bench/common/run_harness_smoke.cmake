# Included by each harness's smoke_test.cmake (run by ctest with -DBENCH=<harness> -DJSON=<path>):
# runs the harness on its --smoke set, checks that it succeeded and printed the seed and a waymark
# row, and leaves the report's JSON in `json`, its cell count in `cell_count` and the index of the
# last cell in `last`.
file(REMOVE ${JSON})
execute_process(COMMAND ${BENCH} --smoke --repeats 1 --json ${JSON} RESULT_VARIABLE result
                OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${BENCH} --smoke failed (${result}):\n${output}\n${errors}")
endif()
if(NOT output MATCHES "seed [0-9]+" OR NOT output MATCHES "\\| waymark \\|")
  message(FATAL_ERROR "the report lacks the seed or the waymark row:\n${output}")
endif()
file(READ ${JSON} json)
string(JSON mode GET "${json}" mode)
if(NOT mode STREQUAL "smoke")
  message(FATAL_ERROR "expected mode smoke in ${JSON}, got ${mode}")
endif()
string(JSON cell_count LENGTH "${json}" cells)
math(EXPR last "${cell_count} - 1")
