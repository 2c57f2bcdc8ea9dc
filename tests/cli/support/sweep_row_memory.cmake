# cli.inject_sweep_row_memory (inject_tests.cmake): what one row of a sweep costs in memory,
# the figure the size limits of docs/sweep.md ("Limits") rest on. Two Monte Carlo sweeps of
# 2-step runs with 4 drawn keys, 10,000 and 40,000 cases, run under GNU time; the growth of
# the peak RSS per row must stay within sweep_row_bytes + 4 x sweep_value_bytes = 5,000 bytes
# (include/trackline/study/sweep.hpp), so a sweep at the limit, 400,000 runs with 4 keys,
# stays within its 3 GB. Parameters: EXE, TIME, BASE, WORK.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(COPY "${BASE}" DESTINATION "${WORK}")
get_filename_component(base_name "${BASE}" NAME)
set(peaks "")
foreach(cases 10000 40000)
  file(WRITE "${WORK}/mc${cases}.yaml"
"base: ${base_name}
controllers: [tlc]
set: {simulation.duration: 0.02}
monte_carlo:
  seed: 1
  cases: ${cases}
  draws:
    vessel.T: {uniform: [0.3, 0.4]}
    vessel.K: {uniform: [0.6, 0.8]}
    disturbance.constant: {uniform: [0, 0.01]}
    controller.k: {uniform: [0.9, 1.1]}
")
  execute_process(COMMAND "${TIME}" -f "peak_kib=%M" "${EXE}" sweep mc${cases}.yaml --out out${cases} --no-figures --jobs 1
    WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "sweep of ${cases} cases: exit ${code}\n${err}")
  endif()
  if(NOT err MATCHES "peak_kib=([0-9]+)")
    message(FATAL_ERROR "no peak RSS from GNU time:\n${err}")
  endif()
  list(APPEND peaks ${CMAKE_MATCH_1})
  message(STATUS "${cases} cases x 1 controller, 4 keys: peak RSS ${CMAKE_MATCH_1} KiB")
endforeach()
list(GET peaks 0 small)
list(GET peaks 1 large)
math(EXPR per_row "(${large} - ${small}) * 1024 / 30000")
message(STATUS "${per_row} bytes a row (limit 7000)")
# The limits assume 6 000 bytes a row and 250 a key (study/sweep.hpp): 7 000 with these 4 keys.
if(per_row GREATER 7000)
  message(FATAL_ERROR "a row costs ${per_row} bytes, more than the 7000 the limits assume")
endif()
