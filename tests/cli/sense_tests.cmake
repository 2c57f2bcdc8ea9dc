# Issue 12, items 7, 9 (check's printed scenario) and 10: no silent nonsense, and messages
# that blame the right key (docs/reliability.md section 14).

set(F ${TRACKLINE_CLI_FIXTURES})
set(S ${PROJECT_SOURCE_DIR}/scenarios)

# ---- check's output read back means the same (item 9) ------------------------------------
file(GLOB sense_scenarios ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
list(FILTER sense_scenarios EXCLUDE REGEX "/sweep-[^/]*\\.yaml$")
list(APPEND sense_scenarios ${F}/sense_partial_model.yaml)
list(JOIN sense_scenarios "|" sense_scenario_list)
add_test(NAME cli.sense_check_roundtrip
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${TRACKLINE_CLI_WORK}/sense_check_roundtrip
                 "-DSCENARIOS=${sense_scenario_list}" -DOVERRIDE=vessel.T=0.5
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/check_roundtrip.cmake)
set_tests_properties(cli.sense_check_roundtrip PROPERTIES LABELS cli)

# ---- refused: exit 65, the key named, nothing written ---------------------------------------
trackline_cli_test(sense_interval_below_step CODE 65
  ARGS run ${F}/short.yaml --set output.interval=1e-12 --out out
  STDERR_HAS "output.interval" "whole multiple (>= 1) of simulation.step" ABSENT out)
trackline_cli_test(sense_sine_aliased CODE 65
  ARGS run ${F}/short.yaml --set "disturbance.sine[0].frequency=628" --out out
  STDERR_HAS "disturbance.sine[0].frequency: 628 is not resolved by simulation.step = 0.01 s" "must be < pi (Nyquist)" ABSENT out)
trackline_cli_test(sense_sine_1e300 CODE 65
  ARGS run ${F}/short.yaml --set "disturbance.sine[0].frequency=1e300" --out out
  STDERR_HAS "disturbance.sine[0].frequency: 1e+300 is not resolved" ABSENT out)
trackline_cli_test(sense_waves_aliased CODE 65
  ARGS run ${F}/short.yaml --set environment.waves.significant_height=1 --set environment.waves.peak_frequency=400
  --out out STDERR_HAS "environment.waves.peak_frequency: 400 is not resolved" ABSENT out)
trackline_cli_test(sense_sine_missing_amplitude CODE 65
  ARGS run ${F}/short.yaml --set "disturbance.sine=[{frequency: 0.1, phase: 0}]" --out out
  STDERR_HAS "disturbance.sine[0].amplitude: is missing" ABSENT out)
trackline_cli_test(sense_long_run_refused CODE 65
  ARGS run ${F}/short.yaml --set simulation.duration=1e9 --out out
  STDERR_HAS "simulation.duration" "estimated" "--allow-long" ABSENT out)
trackline_cli_test(sense_step_bound_blames_zeta CODE 65
  ARGS run ${F}/short.yaml --set controller.zeta=100 --out out
  STDERR_HAS "--set controller.zeta=100: controller.zeta: gives an RK4 step bound below simulation.step" ABSENT out)
trackline_cli_test(sense_fdo_beta_tiny CODE 65
  ARGS run ${F}/short.yaml --set controller.fdo.beta=1e-300 --out out
  STDERR_HAS "controller.fdo.beta: 1e-300 must be finite and >= 0.001" ABSENT out)
trackline_cli_test(sense_vessel_T_huge CODE 65
  ARGS run ${F}/short.yaml --set vessel.T=1e300 --out out
  STDERR_HAS "vessel.T: 1e+300 must be finite and > 0 and <= 10000 s" ABSENT out)
trackline_cli_test(sense_vessel_alpha_huge CODE 65
  ARGS run ${F}/short.yaml --set vessel.alpha=1e10 --out out
  STDERR_HAS "--set vessel.alpha=1e10: vessel.alpha: 1e+10 must be finite and >= 0 and <= 10000 s²" ABSENT out)
trackline_cli_test(sense_current_huge CODE 65
  ARGS run ${F}/short.yaml --set environment.current.speed=1e6 --out out
  STDERR_HAS "--set environment.current.speed=1e6: environment.current.speed: 1e+06 must be finite and >= 0 and <= 10 m/s" ABSENT out)
trackline_cli_test(sense_step_bound_blames_k CODE 65
  ARGS run ${F}/short.yaml --set controller.k=100 --out out
  STDERR_HAS "--set controller.k=100: controller.k: gives an RK4 step bound below simulation.step" ABSENT out)

# ---- warned and fixed: the run goes ahead -------------------------------------------------------
trackline_cli_test(sense_heading_wrapped CODE 0
  ARGS check ${F}/short.yaml --set initial.psi=6
  STDERR_HAS "initial.psi: 6 rad is outside [-pi, pi]: wrapped to -0.28318530717958623 rad"
  STDOUT_HAS "psi: -0.28318530717958623")

# ---- the command line --------------------------------------------------------------------------
trackline_cli_test(sense_unknown_command CODE 64 ARGS Run ${F}/short.yaml
  STDERR_HAS "unknown command 'Run' (did you mean run?)")
trackline_cli_test(sense_unknown_command_far CODE 64 ARGS frobnicate
  STDERR_HAS "unknown command 'frobnicate' (see trackline --help)")
