# Determinism and long runs through the CLI (issue 4, item 8): the same command gives
# byte-identical files whatever the thread count and however often it runs, and a 10^7-step
# run keeps flat memory with an exact clock. (Debug vs Release identity needs two builds:
# scripts/check-determinism.sh, `make test-determinism`.)

set(F ${TRACKLINE_CLI_FIXTURES})
set(W ${TRACKLINE_CLI_WORK})

# ---- sweep: --jobs 3 and 8 give cli.sweep_jobs1's files (sweep_tests.cmake has 1, 2, nproc)
foreach(jobs 3 8)
  trackline_cli_test(sweep_jobs${jobs} CODE 0 ARGS sweep ${F}/sweep_mc.yaml --jobs ${jobs} --out out --no-figures
    FIXTURES_REQUIRED cli_sweep_runs
    SAME out/cases.csv=${W}/sweep_jobs1/out/cases.csv out/summary.json=${W}/sweep_jobs1/out/summary.json
         out/shard.json=${W}/sweep_jobs1/out/shard.json)
endforeach()

# ---- run: the same scenario twice, the same bytes ----------------------------------------
trackline_cli_test(determinism_run_first CODE 0
  ARGS run ${PROJECT_SOURCE_DIR}/scenarios/paper-case3.yaml --out out FIXTURES_SETUP cli_determinism_run
  EXISTS out/trajectory.csv out/summary.json)
trackline_cli_test(determinism_run_again CODE 0
  ARGS run ${PROJECT_SOURCE_DIR}/scenarios/paper-case3.yaml --out out FIXTURES_REQUIRED cli_determinism_run
  SAME out/trajectory.csv=${W}/determinism_run_first/out/trajectory.csv
       out/summary.json=${W}/determinism_run_first/out/summary.json)

# ---- reproduce: --jobs 1 and --jobs 3 write the same files ---------------------------------
# The default set's 9 CSVs and the printed set's 6 (TLC shares the default run there).
set(reproduce_files table2.md results.json)
foreach(k 1 2 3)
  foreach(controller tlc ndo-tlc fdo-tlc)
    list(APPEND reproduce_files case${k}-${controller}.csv)
    if(NOT controller STREQUAL "tlc")
      list(APPEND reproduce_files printed/case${k}-${controller}.csv)
    endif()
  endforeach()
endforeach()
set(reproduce_outputs "")
set(reproduce_same "")
foreach(file ${reproduce_files})
  list(APPEND reproduce_outputs "out/${file}")
  list(APPEND reproduce_same "out/${file}=${W}/determinism_reproduce_jobs1/out/${file}")
endforeach()
trackline_cli_test(determinism_reproduce_jobs1 CODE 0 ARGS reproduce --jobs 1 --no-figures --out out
  FIXTURES_SETUP cli_determinism_reproduce EXISTS ${reproduce_outputs} ABSENT out/printed/case1-tlc.csv)
trackline_cli_test(determinism_reproduce_jobs3 CODE 0 ARGS reproduce --jobs 3 --no-figures --out out
  FIXTURES_REQUIRED cli_determinism_reproduce SAME ${reproduce_same})

# ---- a 10^7-step run: flat peak RSS, exact clock (support/long_run.cmake) ---------------------
# With STREAMED_ROWS the short span is run again with a row every step (10^6 rows, ~220 MB of
# CSV, deleted afterwards) and must peak no higher: the trajectory is streamed to disk.
# About 5-20 s in Release. Under a sanitizer (ASan + UBSan make the loop 5-20x slower and
# its shadow memory blurs the RSS) the pair is 10^6 / 10^5 steps instead: still a factor of
# 10 in steps at the same row count.
find_program(TRACKLINE_GNU_TIME time)
if(NOT TRACKLINE_GNU_TIME)
  message(STATUS "GNU time not found (Debian package time): cli.long_run_flat_memory is not added")
else()
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
    set(long_steps 1000000)
  else()
    set(long_steps 10000000)
  endif()
  add_test(NAME cli.long_run_flat_memory
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackline_cli> -DTIME=${TRACKLINE_GNU_TIME}
            -DSCENARIO=${F}/long_run.yaml -DWORK=${W}/long_run_flat_memory -DLONG_STEPS=${long_steps}
            -DSTREAMED_ROWS=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/long_run.cmake)
  set_tests_properties(cli.long_run_flat_memory PROPERTIES LABELS "cli;long" TIMEOUT 600)
endif()

# ---- a streamed trajectory whose write fails part way: exit 74, nothing replaced ----------
# (support/streamed_write_error.sh: a file size limit stands in for a full disk; 11.5 MB of
# CSV against a limit of at most 1 MB.)
find_program(TRACKLINE_SH sh)
if(TRACKLINE_SH)
  add_test(NAME cli.run_streamed_write_error
    COMMAND ${TRACKLINE_SH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/streamed_write_error.sh $<TARGET_FILE:trackline_cli>
            ${PROJECT_SOURCE_DIR}/scenarios/paper-case1.yaml ${W}/run_streamed_write_error)
  set_tests_properties(cli.run_streamed_write_error PROPERTIES LABELS cli TIMEOUT 60
                       ENVIRONMENT TRACKLINE_CHECK_INVARIANTS=1)
endif()
