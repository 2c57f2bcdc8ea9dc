# Output directories, figures and signals (issue 12, items 2, 3 and 9; docs/reliability.md
# section 12): one process per output directory, stale files of an earlier run removed,
# figures that fail or hang costing no data (exit 69), SIGINT/SIGTERM leaving no temporaries
# and the previous outputs untouched, and stdout write errors as exit 74. Each case is one
# invocation of support/output_safety.sh.
find_program(TRACKLINE_BASH bash)
find_program(TRACKLINE_SETPRIV setpriv)
if(TRACKLINE_BASH)
  set(cases lock stale merge_out_is_input merge_prints_after_commit gnuplot_fails reproduce_gnuplot_fails
      gnuplot_hangs signal_run_TERM signal_run_INT signal_gnuplot full_device closed_pipe
      stale_foreign stale_changed input_is_output planted_temporary)
  if(TRACKLINE_SETPRIV)
    list(APPEND cases sweep_unwritable)
  else()
    message(STATUS "setpriv not found (util-linux): cli.output_safety.sweep_unwritable is not added")
  endif()
  foreach(case ${cases})
    add_test(NAME cli.output_safety.${case}
             COMMAND ${TRACKLINE_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/output_safety.sh
                     $<TARGET_FILE:trackline_cli> ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures
                     ${CMAKE_CURRENT_BINARY_DIR}/cli-work/output_safety_${case} ${case})
    set_tests_properties(cli.output_safety.${case} PROPERTIES LABELS cli TIMEOUT 300)
  endforeach()
endif()
