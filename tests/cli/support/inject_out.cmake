# cli.inject_out_newline (inject_tests.cmake): `trackline run` into an --out whose name holds a
# newline, a quote and a gnuplot command. Before, the path went raw into a comment line of
# route.gp and signals.gp, and gnuplot ran the `system(...)` on the next line when it
# rendered the figures. Now the run succeeds, the scripts hold the path only as escaped
# strings, the command never runs, and stdout shows the path with \n, not a raw newline.
# Parameters: EXE, WORK, SCENARIO.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(out "o'\nsystem('touch pwned')\n#")
execute_process(COMMAND "${EXE}" run "${SCENARIO}" --set simulation.duration=2 --out "${out}"
  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
message(STATUS "exit code ${code}\n-- stdout:\n${stdout}\n-- stderr:\n${stderr}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "expected exit code 0, got ${code}")
endif()
if(EXISTS "${WORK}/pwned")
  message(FATAL_ERROR "the command in --out ran: ${WORK}/pwned exists")
endif()
foreach(name route signals)
  set(script "${WORK}/${out}/${name}.gp")
  if(NOT EXISTS "${script}")
    message(FATAL_ERROR "missing ${script}")
  endif()
  file(STRINGS "${script}" lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*system")
      message(FATAL_ERROR "${name}.gp has a line that runs a command: ${line}")
    endif()
  endforeach()
endforeach()
string(FIND "${stdout}" "o'\\nsystem('touch pwned')\\n#/" escaped)
if(escaped EQUAL -1)
  message(FATAL_ERROR "stdout does not show --out escaped (o'\\nsystem(...)\\n#)")
endif()
string(FIND "${stdout}" "o'\nsystem" raw)
if(NOT raw EQUAL -1)
  message(FATAL_ERROR "stdout holds --out with a raw newline")
endif()
