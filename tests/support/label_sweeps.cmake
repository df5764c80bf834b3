# Run after a test program is built: labels its cases in doctest's test suite
# "sweep" (support/sweep.h) LABEL ("core.site.sweep") and gives them the cost
# that starts them first, in a file ctest includes after the program's
# discovered tests. PROGRAM, PREFIX (the tests' name prefix), LABEL and OUT
# are given with -D.
execute_process(COMMAND "${PROGRAM}" --test-suite=sweep --list-test-cases
  OUTPUT_VARIABLE output RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} could not list its sweeps: ${result}\n${output}")
endif()
string(REPLACE "\n" ";" lines "${output}")
set(script "")
foreach(line IN LISTS lines)
  if(line STREQUAL "" OR line MATCHES "^=+$" OR line MATCHES "^\\[doctest\\] ")
    continue()
  endif()
  string(APPEND script "set_tests_properties([==[${PREFIX}${line}]==] PROPERTIES LABELS ${LABEL} COST 1000)\n")
endforeach()
file(WRITE "${OUT}" "${script}")
