# Flat memory over a long run (issue 4, item 8): `trackline run` on the same scenario for
# LONG_STEPS and for LONG_STEPS / 10 steps, both with output.interval chosen so that the
# trajectory has the same 10^4 rows. The peak RSS (GNU time's %M) of the long run must stay
# within max(2 MiB, 5 %) of the short run's: nothing in the loop may grow with the step count.
# Also checks that the clock ends exactly at LONG_STEPS * h (the last CSV row's t_s) and that
# summary.json counts every step. Invoked by tests/cli/determinism_tests.cmake as
#   cmake -DEXE=... -DTIME=/usr/bin/time -DSCENARIO=... -DWORK=... -DLONG_STEPS=10000000 -P long_run.cmake
# The scenario's step must be 1e-3 s.
#
# With -DSTREAMED_ROWS=1 it also runs the short span with a row every step (100x the rows)
# and requires the same peak: `trackline run` streams each row to the file as the run
# records it (OutputBatch::open, TrajectoryCsvWriter) instead of holding every sample and
# the whole text in memory. Before streaming, RSS grew by ~550 bytes a row (10^6 rows
# peaked at ~550 MB); streamed, 10^6 rows peak at ~6 MB, like 10^4. That run's CSV
# (~220 MB for 10^6 rows) is checked for size and first/last rows, then deleted.

cmake_minimum_required(VERSION 3.23)
foreach(required EXE TIME SCENARIO WORK LONG_STEPS)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "long_run.cmake: ${required} is not set")
  endif()
endforeach()

set(step 0.001)
set(rows 10000)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(failures "")

# run_measured(<label> <steps> [<rows>]): runs the scenario for <steps> steps with <rows>
# trajectory rows (default 10^4); sets <label>_rss [KiB] and <label>_seconds.
function(run_measured label steps)
  if(ARGC GREATER 2)
    set(rows ${ARGV2})
  endif()
  # duration = steps * 1e-3 s and interval = duration / 10^4, as exact decimal text.
  math(EXPR duration_ms "${steps}")
  math(EXPR whole "${duration_ms} / 1000")
  math(EXPR interval_us "${duration_ms} / ${rows} * 1000")  # [1e-6 s]; steps is a multiple of 10^4
  math(EXPR interval_whole "${interval_us} / 1000000")
  math(EXPR interval_fraction "${interval_us} % 1000000 + 1000000")
  string(SUBSTRING "${interval_fraction}" 1 6 interval_fraction)
  set(interval "${interval_whole}.${interval_fraction}")
  string(TIMESTAMP start "%s")
  execute_process(
    COMMAND "${TIME}" -f "%M %e" -o "${WORK}/${label}.time"
            "${EXE}" run "${SCENARIO}" --set simulation.duration=${whole} --set output.interval=${interval}
            --out "${WORK}/${label}"
    WORKING_DIRECTORY "${WORK}"
    RESULT_VARIABLE code
    OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  message(STATUS "trackline run (${steps} steps, duration ${whole} s, interval ${interval} s): exit ${code}\n${out}${err}")
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "long_run.cmake: the ${label} run exited ${code}")
  endif()
  file(READ "${WORK}/${label}.time" measured)
  # GNU time writes "Command exited with non-zero status" first when it fails; the last line
  # is ours.
  string(REGEX MATCH "([0-9]+) ([0-9.]+)[ \t\r\n]*$" matched "${measured}")
  if(NOT matched)
    message(FATAL_ERROR "long_run.cmake: cannot read the peak RSS from '${measured}'")
  endif()
  set(${label}_rss ${CMAKE_MATCH_1} PARENT_SCOPE)
  set(${label}_seconds ${CMAKE_MATCH_2} PARENT_SCOPE)
endfunction()

math(EXPR short_steps "${LONG_STEPS} / 10")
run_measured(short ${short_steps})
run_measured(long ${LONG_STEPS})
if(STREAMED_ROWS)
  run_measured(every_step ${short_steps} ${short_steps})
endif()

# The margin: 2 MiB or 5 % of the short run's peak, whichever is larger.
math(EXPR margin "${short_rss} / 20")
if(margin LESS 2048)
  set(margin 2048)
endif()
math(EXPR limit "${short_rss} + ${margin}")
message(STATUS "peak RSS: ${short_steps} steps ${short_rss} KiB (${short_seconds} s), "
               "${LONG_STEPS} steps ${long_rss} KiB (${long_seconds} s); limit ${limit} KiB")
if(long_rss GREATER limit)
  string(APPEND failures "  - peak RSS grew with the step count: ${long_rss} KiB for ${LONG_STEPS} steps, "
                         "${short_rss} KiB for ${short_steps} (limit ${limit} KiB)\n")
endif()
if(STREAMED_ROWS)
  message(STATUS "peak RSS with a row every step: ${every_step_rss} KiB (${every_step_seconds} s)")
  if(every_step_rss GREATER limit)
    string(APPEND failures "  - peak RSS grew with the row count: ${every_step_rss} KiB for ${short_steps} rows, "
                           "${short_rss} KiB for ${rows} (limit ${limit} KiB): the CSV is not streamed\n")
  endif()
  # The streamed file is whole: a row per step (each at least 12 numbers and 12
  # separators, 24 bytes), its first row at t = 0 and its last at the end of the span. Read
  # only its ends: the whole file would not fit comfortably in CMake's memory.
  set(streamed "${WORK}/every_step/trajectory.csv")
  file(SIZE "${streamed}" streamed_size)
  math(EXPR streamed_minimum "(${short_steps} + 1) * 24")
  if(streamed_size LESS streamed_minimum)
    string(APPEND failures "  - every_step/trajectory.csv has ${streamed_size} bytes, fewer than the "
                           "${streamed_minimum} of ${short_steps} + 1 rows\n")
  endif()
  file(READ "${streamed}" head LIMIT 4096)
  string(REGEX MATCH "^t_s,[^\n]*\n0," first_row "${head}")
  if(NOT first_row)
    string(APPEND failures "  - every_step/trajectory.csv does not start with the header and a row at t = 0\n")
  endif()
  math(EXPR tail_offset "${streamed_size} - 1024")
  file(READ "${streamed}" tail OFFSET ${tail_offset})
  math(EXPR short_end_time "${short_steps} / 1000")
  string(REGEX MATCH "\n([^,\n]*),[^\n]*\n$" last_row "${tail}")
  if(NOT CMAKE_MATCH_1 STREQUAL "${short_end_time}")
    string(APPEND failures "  - every_step/trajectory.csv's last row has t_s '${CMAKE_MATCH_1}', "
                           "expected '${short_end_time}' (not whole?)\n")
  endif()
  file(REMOVE_RECURSE "${WORK}/every_step")
endif()

# The trajectory: header + 10^4 + 1 rows (step 0 and every interval), the last at exactly
# LONG_STEPS * 1e-3 s, written in shortest round-trip form (a whole number prints bare).
math(EXPR end_time "${LONG_STEPS} / 1000")
file(STRINGS "${WORK}/long/trajectory.csv" lines)
list(LENGTH lines count)
math(EXPR expected_count "${rows} + 2")
if(NOT count EQUAL expected_count)
  string(APPEND failures "  - long/trajectory.csv has ${count} lines, expected ${expected_count}\n")
endif()
list(GET lines -1 last)
string(REGEX MATCH "^[^,]*" last_time "${last}")
if(NOT last_time STREQUAL "${end_time}")
  string(APPEND failures "  - the last row's t_s is '${last_time}', expected '${end_time}'\n")
endif()

file(READ "${WORK}/long/summary.json" summary)
string(JSON steps ERROR_VARIABLE error GET "${summary}" steps)
if(error OR NOT steps STREQUAL "${LONG_STEPS}")
  string(APPEND failures "  - summary.json steps is '${steps}' ${error}, expected ${LONG_STEPS}\n")
endif()
string(JSON duration ERROR_VARIABLE error GET "${summary}" duration)
if(error OR NOT duration EQUAL end_time)
  string(APPEND failures "  - summary.json duration is '${duration}' ${error}, expected ${end_time}\n")
endif()

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "long run checks failed:\n${failures}")
endif()
