# End-to-end tests of --format csv|mat|both (docs/cli.md "MAT files"): which files each
# command writes, that a MAT file is byte-identical from run to run and between `sweep` and
# `merge`, and, with GNU Octave on PATH, that `load` gives the documented variables with the
# numbers of the CSV and JSON files and a one-line plot. tests/io/test_mat.cpp reads the
# files back with libmatio and checks them bit for bit.

set(F ${TRACKLINE_CLI_FIXTURES})
set(W ${TRACKLINE_CLI_WORK})
set(mat_runs FIXTURES_SETUP cli_mat_runs)
set(needs_mat_runs FIXTURES_REQUIRED cli_mat_runs)

# ---- run --------------------------------------------------------------------------------
trackline_cli_test(mat_run_both CODE 0 ARGS run ${F}/short.yaml --format both --no-figures --out out ${mat_runs}
  STDOUT_HAS "out/trajectory.csv" "out/trajectory.mat"
  EXISTS out/trajectory.csv out/summary.json out/trajectory.mat out/route.gp out/signals.gp
  ABSENT "out/.*" out/route.png
  FILE_HAS "out/trajectory.mat=MATLAB 5.0 MAT-file, written by trackline")
trackline_cli_test(mat_run_mat CODE 0 ARGS run ${F}/short.yaml --format mat --out out ${needs_mat_runs}
  STDOUT_HAS "out/trajectory.mat"
  EXISTS out/summary.json out/trajectory.mat
  ABSENT out/trajectory.csv out/route.gp out/signals.gp out/route.svg "out/.*"
  JSON out/summary.json JSON_KEYS ${TRACKLINE_CLI_SUMMARY_KEYS}
  SAME out/trajectory.mat=${W}/mat_run_both/out/trajectory.mat)
trackline_cli_test(mat_run_csv_default CODE 0 ARGS run ${F}/short.yaml --format csv --no-figures --out out
  EXISTS out/trajectory.csv out/summary.json ABSENT out/trajectory.mat "out/.*")
trackline_cli_test(mat_bad_format CODE 64 ARGS run ${F}/short.yaml --format xlsx --out out
  STDERR_HAS "--format" "xlsx" ABSENT out)

# ---- compare ----------------------------------------------------------------------------
set(mat_compare compare ${PROJECT_SOURCE_DIR}/scenarios/route-lawn-mower.yaml --controllers tlc,fdo-tlc --no-figures
    --set simulation.duration=30 --out out)
trackline_cli_test(mat_compare_both CODE 0 ARGS ${mat_compare} --format both ${mat_runs}
  STDOUT_HAS "results.mat"
  EXISTS out/results.json out/results.mat out/tlc.csv out/fdo-tlc.csv out/route.gp ABSENT "out/.*"
  JSON out/results.json JSON_AT controllers/tlc JSON_EQ csv=tlc.csv)
trackline_cli_test(mat_compare_mat CODE 0 ARGS ${mat_compare} --format mat ${needs_mat_runs}
  EXISTS out/results.json out/results.mat out/comparison.md
  ABSENT out/tlc.csv out/fdo-tlc.csv out/route.gp "out/.*"
  SAME out/results.mat=${W}/mat_compare_both/out/results.mat)

# ---- sweep and merge --------------------------------------------------------------------
trackline_cli_test(mat_sweep_both CODE 0 ARGS sweep ${F}/sweep_mc.yaml --jobs 2 --format both --no-figures --out out
  ${mat_runs}
  EXISTS out/cases.csv out/cases.mat out/rows.json out/summary.json out/shard.json out/itae.gp ABSENT "out/.*")
trackline_cli_test(mat_sweep_mat_jobs1 CODE 0 ARGS sweep ${F}/sweep_mc.yaml --jobs 1 --format mat --out out
  ${needs_mat_runs}
  EXISTS out/cases.mat out/rows.json out/summary.json ABSENT out/cases.csv out/itae.gp out/itae.svg "out/.*"
  SAME out/cases.mat=${W}/mat_sweep_both/out/cases.mat out/summary.json=${W}/mat_sweep_both/out/summary.json)
trackline_cli_test(mat_merge CODE 0 ARGS merge ${W}/mat_sweep_both/out --format mat --out out ${needs_mat_runs}
  EXISTS out/cases.mat ABSENT out/cases.csv "out/.*"
  SAME out/cases.mat=${W}/mat_sweep_both/out/cases.mat)
trackline_cli_test(mat_sweep_failures_name_the_mat CODE 1 NO_INVARIANT_CHECKS ARGS sweep ${F}/sweep_grid.yaml --format mat --out out
  STDERR_HAS "their reasons are in out/cases.mat" EXISTS out/cases.mat ABSENT out/cases.csv)

# ---- GNU Octave loads them --------------------------------------------------------------
find_program(TRACKLINE_OCTAVE octave-cli)
if(TRACKLINE_OCTAVE)
  # Each test is one Octave process (about a second); an assert that fails exits 1.
  function(trackline_octave_test name dir script)
    add_test(NAME cli.${name} COMMAND ${TRACKLINE_OCTAVE} --no-gui --norc --quiet --eval "${script}")
    set_tests_properties(cli.${name} PROPERTIES LABELS cli WORKING_DIRECTORY ${W}/${dir}/out
                         FIXTURES_REQUIRED cli_mat_runs TIMEOUT 60)
  endfunction()
  trackline_octave_test(octave_run mat_run_both
    "load('trajectory.mat'); \
     csv = dlmread('trajectory.csv', ',', 1, 0); j = jsondecode(fileread('summary.json')); \
     assert(isstruct(trajectory) && isstruct(summary)); \
     assert(size(csv, 1) == 121 && numel(trajectory.t_s) == 121); \
     assert(trajectory.t_s, csv(:, 1), -eps); assert(trajectory.x_m, csv(:, 2), -eps); \
     assert(trajectory.rudder_angle_rad, csv(:, end), -eps); \
     assert(strcmp(summary.controller, 'fdo-tlc') && strcmp(summary.status, j.status)); \
     assert(summary.itae_we, j.itae_we, -eps); assert(summary.steps == 6000); \
     assert(isnan(summary.route_end_time)); \
     figure('visible', 'off'); h = plot(trajectory.x_m, trajectory.y_m); \
     assert(numel(get(h, 'xdata')) == 121);")
  trackline_octave_test(octave_compare mat_compare_both
    "load('results.mat'); j = jsondecode(fileread('results.json')); \
     assert(strcmp(scenario, 'route-lawn-mower') && duration == 30); \
     assert(isequal(fieldnames(controllers), {'tlc'; 'fdo_tlc'})); \
     assert(strcmp(controllers.fdo_tlc.display_name, 'FDO-TLC')); \
     assert(controllers.tlc.itae_we, j.controllers.tlc.itae_we, -eps); \
     tlc = dlmread('tlc.csv', ',', 1, 0); assert(controllers.tlc.trajectory.y_m, tlc(:, 3), -eps); \
     figure('visible', 'off'); \
     h = plot(controllers.tlc.trajectory.x_m, controllers.tlc.trajectory.y_m, \
              controllers.fdo_tlc.trajectory.x_m, controllers.fdo_tlc.trajectory.y_m); \
     assert(numel(h) == 2);")
  trackline_octave_test(octave_sweep mat_sweep_both
    "load('cases.mat'); \
     assert(numel(cases.case_) == 36 && iscellstr(cases.controller) && strcmp(cases.controller{3}, 'fdo-tlc')); \
     assert(cases.vessel_K(1), 0.6309966497680212, -eps); \
     assert(all(strcmp(cases.status, 'converged') | strcmp(cases.status, 'not_converged'))); \
     j = jsondecode(fileread('summary.json')); \
     assert(summary.controllers.tlc.metrics.itae_we.q50, j.controllers.tlc.metrics.itae_we.q50, -eps); \
     assert(summary.cases == 12); \
     figure('visible', 'off'); h = plot(cases.vessel_K, cases.itae_we, 'o'); assert(ishandle(h));")
else()
  message(STATUS "octave-cli not found: the Octave tests of the MAT files are skipped (apt-get install octave)")
endif()

# --format is on the four commands' --help.
foreach(command run compare sweep merge)
  trackline_cli_test(help_${command}_format CODE 0 ARGS ${command} --help STDOUT_HAS "--format" "csv" "both" "MAT")
endforeach()
