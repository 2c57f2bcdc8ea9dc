# Numbers with units (docs/scenario-format.md, "Units"; issue 25 item 3): an angle given in
# degrees runs as the same angle in rad, a bare number that cannot be radians is refused with
# the degrees suggested (exit 65, as every invalid scenario), and check prints a value back in
# the unit it was given in.

set(F ${TRACKLINE_CLI_FIXTURES})
set(W ${TRACKLINE_CLI_WORK})

trackline_cli_test(units_run_radians CODE 0 ARGS run ${F}/units_radians.yaml --no-figures --out out
  FIXTURES_SETUP cli_units_run EXISTS out/trajectory.csv)
# The same bytes from `10 deg` in the file and `10°` from --set: the limit is the same double.
# The limit shapes these runs (without it the rudder reaches 0.219 rad, 12.5°), so a wrong
# conversion (10 rad: no limit) would change the trajectory.
trackline_cli_test(units_run_degrees CODE 0 ARGS run ${F}/units_degrees.yaml --no-figures --out out
  FIXTURES_REQUIRED cli_units_run SAME out/trajectory.csv=${W}/units_run_radians/out/trajectory.csv)
trackline_cli_test(units_run_set_degrees CODE 0
  ARGS run ${F}/units_radians.yaml --set "rudder.max_angle=10°" --no-figures --out out
  FIXTURES_REQUIRED cli_units_run SAME out/trajectory.csv=${W}/units_run_radians/out/trajectory.csv)
# The issue's case: `35 deg` is math.radians(35) = 0.6108652381980153 rad, bit for bit.
trackline_cli_test(units_run_35_radians CODE 0
  ARGS run ${F}/units_radians.yaml --set rudder.max_angle=0.6108652381980153 --no-figures --out out
  FIXTURES_SETUP cli_units_run_35 EXISTS out/trajectory.csv)
trackline_cli_test(units_run_35_degrees CODE 0
  ARGS run ${F}/units_radians.yaml --set "rudder.max_angle=35 deg" --no-figures --out out
  FIXTURES_REQUIRED cli_units_run_35 SAME out/trajectory.csv=${W}/units_run_35_radians/out/trajectory.csv)

trackline_cli_test(units_bare_degrees_refused CODE 65 ARGS run ${F}/units_radians.yaml --set rudder.max_angle=35 --out out
  STDERR_HAS "--set rudder.max_angle=35: rudder.max_angle: 35 cannot be radians: it must be finite and > 0 and <= π/2 rad"
             "write `35 deg` for degrees"
  ABSENT out)
trackline_cli_test(units_wrong_unit_refused CODE 65 ARGS check ${F}/units_radians.yaml --set "vessel.speed=3 deg"
  STDERR_HAS "vessel.speed: '3 deg': the unit deg does not fit this key, whose unit is m/s (write a bare number in m/s)")
trackline_cli_test(units_check_keeps_the_unit CODE 0 ARGS check ${F}/units_degrees.yaml --set "initial.psi=-10°"
  STDOUT_HAS "  max_angle: 10 deg " "  psi: -10° " LOOSE_STDERR)

trackline_cli_test(units_sweep_grid CODE 0 ARGS sweep units_sweep.yaml --no-figures --out out
  COPY ${F}/units_sweep.yaml ${F}/units_radians.yaml
  FILE_HAS "out/cases.csv=0.3490658503988659" "out/cases.csv=0.6108652381980153" "out/cases.csv=0.5")
