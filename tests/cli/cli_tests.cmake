# End-to-end tests of the trackline CLI: each case runs the executable once through
# cli/support/expect.cmake and checks the exit code, the message and the files left behind.
# Run them alone with: ctest --test-dir build -L cli

set(TRACKLINE_CLI_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures)
set(TRACKLINE_CLI_WORK ${CMAKE_CURRENT_BINARY_DIR}/cli-work)
set(TRACKLINE_CLI_HEADER
    "t_s,x_m,y_m,psi_rad,r_rad_s,cross_track_m,rudder_rad,rudder_command_rad,we_rad,we_nominal_rad,eta_rad_s2,eta_hat_rad_s2,along_track_m,path_tangent_rad,curvature_1_m,segment,course_rad,speed_m_s,rudder_angle_rad")
set(TRACKLINE_CLI_SUMMARY_KEYS controller scenario status itae_we iae_y itae_y final_abs_y final_abs_we max_abs_rudder
    total_rudder_variation switches steps step duration)

# trackline_cli_test(<name> CODE <exit code> ARGS <arg>... [check...]) adds test cli.<name>;
# the checks are the parameters of expect.cmake. Lists are passed joined by "|".
# The CLI runs with the invariant harness on (TRACKLINE_CHECK_INVARIANTS=1) unless the test
# says NO_INVARIANT_CHECKS: only tests of a deliberately non-finite run do.
function(trackline_cli_test name)
  set(flags LOOSE_STDERR NO_INVARIANT_CHECKS)
  set(scalars CODE STDOUT_TO STDOUT_TABLE_WIDTH JSON JSON_AT JSON_LENGTH CSV CSV_HEADER CSV_ROWS PATH_ENV FIXTURES_SETUP
              FIXTURES_REQUIRED)
  set(lists ARGS STDOUT_HAS STDERR_HAS PREPARE EXISTS ABSENT FILE_HAS JSON_KEYS JSON_EQ JSON_NULL CSV_CELLS SAME COPY)
  cmake_parse_arguments(PARSE_ARGV 1 T "${flags}" "${scalars}" "${lists}")
  if(T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "trackline_cli_test(${name}): unknown arguments ${T_UNPARSED_ARGUMENTS}")
  endif()
  set(defines -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${TRACKLINE_CLI_WORK}/${name})
  foreach(key CODE STDOUT_TO STDOUT_TABLE_WIDTH JSON JSON_AT JSON_LENGTH CSV CSV_HEADER CSV_ROWS PATH_ENV)
    if(DEFINED T_${key})
      list(APPEND defines "-D${key}=${T_${key}}")
    endif()
  endforeach()
  foreach(key ${lists})
    if(DEFINED T_${key})
      list(JOIN T_${key} "|" joined)
      list(APPEND defines "-D${key}=${joined}")
    endif()
  endforeach()
  if(T_LOOSE_STDERR)
    list(APPEND defines -DLOOSE_STDERR=1)
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  if(NOT T_NO_INVARIANT_CHECKS)
    set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT TRACKLINE_CHECK_INVARIANTS=1)
  endif()
  if(T_FIXTURES_SETUP)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP ${T_FIXTURES_SETUP})
  endif()
  if(T_FIXTURES_REQUIRED)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED "${T_FIXTURES_REQUIRED}")
  endif()
endfunction()

set(F ${TRACKLINE_CLI_FIXTURES})

# ---- invalid scenarios: exit 65, the message names the key -------------------------------
# Unknown key, duplicate key, wrong type and the other parser errors: parser_robustness.cmake,
# which checks the exact message line.
trackline_cli_test(out_of_range CODE 65 ARGS run ${F}/out_of_range.yaml --out out
  STDERR_HAS "vessel.T" "-1" "> 0" ABSENT out)
trackline_cli_test(nan_value CODE 65 ARGS run ${F}/nan_value.yaml --out out
  STDERR_HAS "vessel.T" "nan" ABSENT out)
trackline_cli_test(syntax_error CODE 65 ARGS check ${F}/syntax_error.yaml
  STDERR_HAS "syntax_error.yaml:")
trackline_cli_test(bad_interval CODE 65 ARGS run ${F}/bad_interval.yaml --out out
  STDERR_HAS "output.interval" "0.015" "simulation.step" ABSENT out)
trackline_cli_test(set_bad_syntax CODE 65 ARGS check ${F}/short.yaml --set vessel.T
  STDERR_HAS "--set vessel.T" "key.path=value")
trackline_cli_test(set_unknown_key CODE 65 ARGS check ${F}/short.yaml --set vessel.Tx=1
  STDERR_HAS "vessel.Tx" "unknown key" "did you mean")
trackline_cli_test(set_out_of_range CODE 65 ARGS run ${F}/short.yaml --set vessel.T=-1 --out out
  STDERR_HAS "vessel.T" "-1" ABSENT out)

# ---- missing input: exit 66 -----------------------------------------------------------------
trackline_cli_test(missing_scenario CODE 66 ARGS run ${F}/no_such_file.yaml --out out
  STDERR_HAS "no_such_file.yaml" "cannot read" ABSENT out)
trackline_cli_test(scenario_is_directory CODE 66 ARGS check ${F} STDERR_HAS "cannot read")

# ---- usage errors: exit 64 ------------------------------------------------------------------
trackline_cli_test(unknown_flag CODE 64 ARGS run ${F}/short.yaml --bogus STDERR_HAS "--bogus")
trackline_cli_test(missing_argument CODE 64 ARGS run STDERR_HAS "SCENARIO" "required")
trackline_cli_test(missing_option_value CODE 64 ARGS run ${F}/short.yaml --out STDERR_HAS "--out")
trackline_cli_test(no_subcommand CODE 64 ARGS STDERR_HAS "a command is required")
trackline_cli_test(unknown_subcommand CODE 64 ARGS simulate STDERR_HAS "unknown command 'simulate'" "see trackline --help")
trackline_cli_test(defaults_bad_controller CODE 64 ARGS defaults --controller pid STDERR_HAS "--controller" "pid")
trackline_cli_test(reproduce_negative_step CODE 64 ARGS reproduce --step -0.01 --out out
  STDERR_HAS "--step" "-0.01" "> 0" ABSENT out)
trackline_cli_test(reproduce_bad_jobs CODE 64 ARGS reproduce --jobs 0 --out out STDERR_HAS "--jobs" ABSENT out)
trackline_cli_test(reproduce_step_not_a_number CODE 64 ARGS reproduce --step fast --out out
  STDERR_HAS "--step" "not a number" ABSENT out)

# A step that does not divide the duration makes the paper's scenarios invalid.
trackline_cli_test(reproduce_step_not_dividing CODE 65 ARGS reproduce --step 0.03 --out out
  STDERR_HAS "simulation.duration" "520" "simulation.step = 0.03" ABSENT out)

# ---- outputs: whole or not at all; 73 cannot create, 74 cannot write -----------------------
trackline_cli_test(output_is_file CODE 73 ARGS run ${F}/short.yaml --out out PREPARE file:out
  STDERR_HAS "cannot create output directory out" ABSENT "*.tmp.*")
trackline_cli_test(output_under_proc CODE 73 ARGS run ${F}/short.yaml --out /proc/trackline-cli-test/out
  STDERR_HAS "cannot create output directory /proc/trackline-cli-test/out")
trackline_cli_test(output_unwritable CODE 74 ARGS run ${F}/short.yaml --out /proc
  STDERR_HAS "cannot write /proc/trajectory.csv")
# summary.json cannot replace a directory: the batch fails before any rename, so not even
# trajectory.csv (whose temporary was written fine) appears, and no temporary is left.
trackline_cli_test(output_partly_blocked CODE 74 ARGS run ${F}/short.yaml --out out PREPARE dir:out/summary.json
  STDERR_HAS "cannot write out/summary.json" ABSENT out/trajectory.csv "out/.*" "out/*tmp*")
trackline_cli_test(reproduce_output_is_file CODE 73 ARGS reproduce --out out --no-figures PREPARE file:out
  STDERR_HAS "cannot create output directory out" ABSENT "*.tmp.*")

# ---- successful runs ----------------------------------------------------------------------
# 60 s of case 2 leaves the vessel ~30 m off the line: not_converged is a result, exit 0.
trackline_cli_test(run CODE 0 ARGS run ${F}/short.yaml --out out
  STDOUT_HAS "cli-short" "FDO-TLC" "not_converged" "ITAE w_e"
  EXISTS out/trajectory.csv out/summary.json ABSENT "out/.*"
  CSV out/trajectory.csv CSV_HEADER "${TRACKLINE_CLI_HEADER}" CSV_ROWS 121
  JSON out/summary.json JSON_KEYS ${TRACKLINE_CLI_SUMMARY_KEYS} tail_max_abs_y
  JSON_EQ controller=fdo-tlc scenario=cli-short status=not_converged steps=6000 step=0.01 duration=60.0)
trackline_cli_test(run_with_sets CODE 0
  ARGS run ${F}/short.yaml --set controller.type=tlc --set simulation.duration=10 --set output.interval=0 --out out
  CSV out/trajectory.csv CSV_HEADER "${TRACKLINE_CLI_HEADER}" CSV_ROWS 1001
  JSON out/summary.json JSON_EQ controller=tlc steps=1000 duration=10.0)
trackline_cli_test(run_default_out CODE 0 ARGS run ${F}/short.yaml EXISTS out/run/trajectory.csv out/run/summary.json)
trackline_cli_test(check CODE 0 ARGS check ${F}/short.yaml --set vessel.T=0.4
  STDOUT_HAS "name: " "cli-short" "vessel:" "T: 0.4" "duration: 60")

# A numerically failed run: exit 1, but summary.json is a whole result naming the step.
trackline_cli_test(non_finite CODE 1 NO_INVARIANT_CHECKS ARGS run ${F}/non_finite.yaml --out out
  STDOUT_HAS "non_finite" "failed at" STDERR_HAS "non-finite at step 1" "out/summary.json"
  EXISTS out/trajectory.csv ABSENT "out/.*"
  JSON out/summary.json JSON_KEYS ${TRACKLINE_CLI_SUMMARY_KEYS} failed_time
  JSON_EQ status=non_finite failed_step=1 JSON_NULL final_abs_y final_abs_we tail_max_abs_y)

# `defaults` prints a scenario that `check` accepts and `run` runs, for every controller.
foreach(type tlc ndo-tlc fdo-tlc)
  trackline_cli_test(defaults_${type} CODE 0 ARGS defaults --controller ${type}
    STDOUT_HAS "type: ${type}" STDOUT_TO defaults.yaml FIXTURES_SETUP cli_defaults_${type})
  trackline_cli_test(defaults_${type}_check CODE 0 ARGS check ${TRACKLINE_CLI_WORK}/defaults_${type}/defaults.yaml
    STDOUT_HAS "type: ${type}" FIXTURES_REQUIRED cli_defaults_${type})
  trackline_cli_test(defaults_${type}_run CODE 0
    ARGS run ${TRACKLINE_CLI_WORK}/defaults_${type}/defaults.yaml --set simulation.duration=5 --out out
    JSON out/summary.json JSON_EQ controller=${type} steps=500 FIXTURES_REQUIRED cli_defaults_${type})
endforeach()

# ---- help and version -----------------------------------------------------------------------
trackline_cli_test(help CODE 0 ARGS --help STDOUT_HAS "Usage" "reproduce" "run" "check" "defaults" "Exit codes" "65")
foreach(command reproduce run check defaults)
  trackline_cli_test(help_${command} CODE 0 ARGS ${command} --help STDOUT_HAS "Usage" "trackline ${command}" "Exit codes")
endforeach()
trackline_cli_test(version CODE 0 ARGS --version STDOUT_HAS "trackline ${PROJECT_VERSION} (git ")

# ---- reproduce ------------------------------------------------------------------------------
set(TRACKLINE_CLI_RECORD_KEYS controller case parameter_set parameters itae_we paper_itae_we ratio status csv)
# Without gnuplot: data, tables and scripts are written, the figures are not, and stderr says
# how to render them (exit 0).
trackline_cli_test(reproduce_without_gnuplot CODE 0 ARGS reproduce --out out PATH_ENV /nonexistent
  STDOUT_HAS "Table 2" "\"default\"" "\"printed\"" "FDO-TLC" "wall time"
  STDERR_HAS "gnuplot not found: figures not rendered; install gnuplot-nox and run: gnuplot out/figure4.gp"
  EXISTS out/table2.md out/results.json out/case1-tlc.csv out/case2-fdo-tlc.csv out/case3-ndo-tlc.csv
         out/printed/case2-fdo-tlc.csv out/printed/case3-ndo-tlc.csv out/figure4.gp out/figure5.gp out/figure6.gp
  ABSENT out/figure4.png out/figure4.svg out/printed/case1-tlc.csv "out/.*" "out/printed/.*"
  CSV out/case2-fdo-tlc.csv CSV_HEADER "${TRACKLINE_CLI_HEADER}" CSV_ROWS 5201
  JSON out/results.json JSON_LENGTH 18 JSON_KEYS ${TRACKLINE_CLI_RECORD_KEYS}
  JSON_EQ controller=tlc case=1 parameter_set=default paper_itae_we=16.82 status=converged)
# A gnuplot that fails costs only the figures (issue 12, item 3): reproduce writes its data,
# scripts and manifest and exits 69 naming the figure; no rendering of it appears.
find_program(TRACKLINE_FALSE false)
if(TRACKLINE_FALSE)
  set(failing_bin ${CMAKE_CURRENT_BINARY_DIR}/cli-failing-gnuplot)
  file(MAKE_DIRECTORY ${failing_bin})
  file(CREATE_LINK ${TRACKLINE_FALSE} ${failing_bin}/gnuplot SYMBOLIC)
  trackline_cli_test(reproduce_gnuplot_fails CODE 69 ARGS reproduce --out out PATH_ENV ${failing_bin}
    STDERR_HAS "figure not rendered: gnuplot failed on out/figure4.gp (exit status 1)"
    EXISTS out/table2.md out/results.json out/case1-tlc.csv out/figure4.gp out/manifest.json
    ABSENT out/figure4.png out/figure4.svg "out/.*" "out/printed/.*")
endif()
find_program(TRACKLINE_GNUPLOT gnuplot)
if(TRACKLINE_GNUPLOT)
  trackline_cli_test(reproduce_figures CODE 0 ARGS reproduce --out out LOOSE_STDERR
    STDOUT_HAS "Table 2" "wall time"
    EXISTS out/figure4.png out/figure4.svg out/figure5.png out/figure5.svg out/figure6.png out/figure6.svg
    ABSENT "out/.*")
endif()
