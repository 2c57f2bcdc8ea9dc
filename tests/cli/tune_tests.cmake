# `trackline tune SCENARIO|SPEC` (docs/tuning.md "trackline tune", D18-D22): the outputs, the
# replay of the tuned gains with --set, the Mariner done-when of issue 24 and the errors.
set(F ${TRACKLINE_CLI_FIXTURES})

# FDO-TLC's 8 gains of the design rule searched by default, one column each in search.csv.
trackline_cli_test(tune_outputs CODE 0 ARGS tune ${F}/short.yaml --max-evaluations 6 --jobs 1 --out out
  STDOUT_HAS "tune " "itae_y" "start" "tuned (candidate" "replay: trackline run"
  EXISTS out/tuned.yaml out/tuned-scenario.yaml out/search.csv out/tune.json out/report.md out/manifest.json
  JSON out/tune.json JSON_KEYS format scenario controller metric aggregate algorithm seed evaluations bounds start best
  improvement set CSV out/search.csv CSV_ROWS 6
  CSV_HEADER "index,controller.omega_n,controller.zeta,controller.k,controller.sold_time_constant,controller.fdo.epsilon,controller.fdo.lyapunov_weight,controller.fdo.beta,controller.fdo.theta_bound,itae_y,failed_cases,feasible,penalised"
  FILE_HAS "out/tuned.yaml=gains: given" "out/tuned.yaml=type: fdo-tlc" "out/report.md=## Result")
# A sweep spec: every case per candidate, the max over them; the spec's one controller.
trackline_cli_test(tune_spec CODE 0 ARGS tune ${F}/sweep_route.yaml --controller fdo-tlc --max-evaluations 4 --aggregate max --jobs 2
  --bound controller.omega_n=1:6 --out out LOOSE_STDERR
  STDOUT_HAS "2 cases, itae_y (max)" JSON out/tune.json JSON_EQ "aggregate=max")

# The same search for any --jobs: a spec of 3 cases with the global algorithm (seeded) on 1 and
# on 3 threads writes byte-identical search.csv, tune.json and tuned.yaml.
set(W ${TRACKLINE_CLI_WORK})
set(TRACKLINE_TUNE_JOBS_ARGS tune ${F}/tune_spec.yaml --algorithm GN_CRS2_LM+LN_SBPLX --seed 3
    --max-evaluations 8 --bound controller.omega_n=1:6 --bound controller.zeta=0.3:2)
trackline_cli_test(tune_jobs1 CODE 0 ARGS ${TRACKLINE_TUNE_JOBS_ARGS} --jobs 1 --out out LOOSE_STDERR
  FIXTURES_SETUP cli_tune_jobs STDOUT_HAS "tlc, 2 gains, 3 cases" EXISTS out/search.csv)
trackline_cli_test(tune_jobs3 CODE 0 ARGS ${TRACKLINE_TUNE_JOBS_ARGS} --jobs 3 --out out LOOSE_STDERR
  FIXTURES_REQUIRED cli_tune_jobs
  SAME out/search.csv=${W}/tune_jobs1/out/search.csv out/tune.json=${W}/tune_jobs1/out/tune.json
       out/tuned.yaml=${W}/tune_jobs1/out/tuned.yaml)

# The tuned gains replay with `run --set` to the reported value, bit for bit.
add_test(NAME cli.tune_replay
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${TRACKLINE_CLI_WORK}/tune_replay
                 -DSCENARIO=${F}/short.yaml "-DTUNE_ARGS=--max-evaluations|10|--metric|iae_y|--jobs|2"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/tune_replay.cmake)
set_tests_properties(cli.tune_replay PROPERTIES LABELS cli ENVIRONMENT TRACKLINE_CHECK_INVARIANTS=1)
# Issue 24's done-when: on the Mariner route the tuned FDO-TLC beats the shipped hand-picked
# gains (which limit-cycle) on ITAE y, without a limit cycle, and replays. About 2 s of CPU.
add_test(NAME cli.tune_mariner_beats_shipped_gains
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${TRACKLINE_CLI_WORK}/tune_mariner
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/ship-mariner-sea.yaml
                 "-DTUNE_ARGS=--max-evaluations|40|--metric|itae_y|--jobs|1" -DBEATS_START=1
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/tune_replay.cmake)
set_tests_properties(cli.tune_mariner_beats_shipped_gains PROPERTIES LABELS cli)

# Errors: the key named with a did-you-mean (exit 65); a bad word (64); a missing file (66).
trackline_cli_test(tune_bad_bound_key CODE 65 ARGS tune ${F}/short.yaml --bound controller.omega_m=1:4 --out out
  STDERR_HAS "controller.omega_m" "did you mean" ABSENT out LOOSE_STDERR)
trackline_cli_test(tune_bad_bound_range CODE 65 ARGS tune ${F}/short.yaml --bound controller.omega_n=4:1 --out out
  STDERR_HAS "--bound controller.omega_n=4:1" "0 < LO < HI" ABSENT out LOOSE_STDERR)
trackline_cli_test(tune_bad_metric CODE 65 ARGS tune ${F}/short.yaml --metric itae_yy --out out
  STDERR_HAS "--metric" "did you mean 'itae_y'" ABSENT out LOOSE_STDERR)
trackline_cli_test(tune_bad_max CODE 65 ARGS tune ${F}/short.yaml --max rms_rudder_rat=1 --out out
  STDERR_HAS "did you mean 'rms_rudder_rate'" ABSENT out LOOSE_STDERR)
trackline_cli_test(tune_bad_algorithm CODE 64 ARGS tune ${F}/short.yaml --algorithm LN_FOO --out out
  STDERR_HAS "LN_SBPLX" ABSENT out)
trackline_cli_test(tune_bad_controller CODE 64 ARGS tune ${F}/short.yaml --controller fdo-tcl --out out
  STDERR_HAS "did you mean fdo-tlc" ABSENT out)
trackline_cli_test(tune_missing CODE 66 ARGS tune missing.yaml --out out STDERR_HAS "missing.yaml" ABSENT out)
# Nothing feasible: every file but the fragment, exit 1.
trackline_cli_test(tune_infeasible CODE 1 ARGS tune ${F}/short.yaml --max-evaluations 3 --max max_abs_rudder=-1
  --out out EXISTS out/search.csv out/tune.json out/report.md ABSENT out/tuned.yaml STDERR_HAS "no candidate was feasible"
  LOOSE_STDERR)
