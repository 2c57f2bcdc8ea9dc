# `trackline tune`'s result replays (issue 24 requirement 2): tune SCENARIO with TUNE_ARGS, then
# `trackline run SCENARIO --set ...` with the overrides tune.json records (and report.md and
# stdout print) must give the reported best value of the metric exactly (the same bits: both
# JSON files write the shortest round-trip text), not end limit_cycle, and `check` must accept
# DIR/tuned-scenario.yaml. With BEATS_START, the best must also be below the start's value.
#   cmake -DEXE=trackline -DWORK=dir -DSCENARIO=s.yaml -DTUNE_ARGS=a|b [-DBEATS_START=1] -P tune_replay.cmake
cmake_minimum_required(VERSION 3.23)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
string(REPLACE "|" ";" tune_args "${TUNE_ARGS}")

execute_process(COMMAND ${EXE} tune ${SCENARIO} ${tune_args} --out ${WORK}/tune WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "tune exited ${code}\n${stdout}\n${stderr}")
endif()
message(STATUS "${stdout}")
file(READ ${WORK}/tune/tune.json summary)
string(JSON metric GET "${summary}" metric)
string(JSON best GET "${summary}" best value)
string(JSON start GET "${summary}" start value)
string(JSON feasible GET "${summary}" best feasible)
if(NOT feasible STREQUAL "ON")
  message(FATAL_ERROR "the best candidate is not feasible: ${summary}")
endif()
string(JSON count LENGTH "${summary}" set)
set(sets)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON s GET "${summary}" set ${i})
  list(APPEND sets --set ${s})
  string(FIND "${stdout}" "--set ${s}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stdout does not print the override --set ${s}")
  endif()
endforeach()

execute_process(COMMAND ${EXE} run ${SCENARIO} ${sets} --out ${WORK}/replay --no-figures WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE code OUTPUT_VARIABLE run_out ERROR_VARIABLE run_err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the replay exited ${code}\n${run_out}\n${run_err}")
endif()
file(READ ${WORK}/replay/summary.json replay)
string(JSON replayed GET "${replay}" ${metric})
string(JSON status GET "${replay}" status)
if(NOT replayed STREQUAL best)
  message(FATAL_ERROR "the replay's ${metric} ${replayed} is not tune's best ${best}")
endif()
if(status STREQUAL "limit_cycle" OR status STREQUAL "non_finite")
  message(FATAL_ERROR "the replay ends ${status}")
endif()
execute_process(COMMAND ${EXE} check ${WORK}/tune/tuned-scenario.yaml RESULT_VARIABLE code OUTPUT_QUIET
                ERROR_VARIABLE check_err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "check refuses tuned-scenario.yaml (${code}): ${check_err}")
endif()
if(BEATS_START)
  # CMake has no floating point: Debian's Python compares the two numbers.
  execute_process(COMMAND /usr/bin/python3 -c "import sys; sys.exit(0 if float('${best}') < float('${start}') else 1)"
                  RESULT_VARIABLE below)
  if(NOT below EQUAL 0)
    message(FATAL_ERROR "the tuned ${metric} ${best} does not beat the start's ${start}")
  endif()
endif()
message(STATUS "${metric}: start ${start}, tuned ${best}, replayed ${replayed} (${status})")
