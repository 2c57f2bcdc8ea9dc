# Issue 21, item 5: no silent nonsense, round three (docs/reliability.md section 19). Each
# value below passed (or ran, or replayed) silently before.

set(F ${TRACKLINE_CLI_FIXTURES})
set(P ${TRACKLINE_CLI_WORK})

# ---- far from the origin; a vessel that does not move: refused at load, exit 65 ---------------
trackline_cli_test(nonsense_far_from_origin CODE 65
  ARGS run ${F}/short.yaml --set initial.x=1e15 --out out
  STDERR_HAS "--set initial.x=1e15: initial.x: 1e+15 is too far from the origin for the step" "U h = 0.05 m"
  ABSENT out)
trackline_cli_test(nonsense_far_route CODE 65
  ARGS check ${F}/short.yaml --set path.type=waypoints --set "path.points=[[0, 0], [1e13, 0], [1e13, 1000]]"
  STDERR_HAS "path.points[1]: 1e+13 is too far from the origin for the step")
trackline_cli_test(nonsense_far_but_resolved CODE 0
  ARGS check ${F}/short.yaml --set initial.x=1e6 --set path.x0=1e6)
trackline_cli_test(nonsense_speed_tiny CODE 65
  ARGS run ${F}/short.yaml --set vessel.speed=1e-300 --out out
  STDERR_HAS "--set vessel.speed=1e-300: vessel.speed: 1e-300 must be finite and >= 0.001 m/s" ABSENT out)

# ---- a switch radius that does not fit the last leg -------------------------------------------
trackline_cli_test(nonsense_last_leg_shorter_than_switch_radius CODE 65
  ARGS check ${F}/short.yaml --set path.type=waypoints --set "path.points=[[0, 0], [1000, 0], [990, 0.001]]"
       --set path.switch_radius=50
  STDERR_HAS "--set path.switch_radius=50: path.switch_radius: 50 must be < the length"
             "of leg 1 (path.points[1] to path.points[2]), the last")

# ---- a radius whose curvature is infinite -------------------------------------------------------
trackline_cli_test(nonsense_circle_radius_subnormal CODE 65
  ARGS check ${F}/short.yaml --set path.type=circle --set path.radius=1e-310
  STDERR_HAS "path.radius: 1e-310 must be large enough that the curvature 1/R is finite")
trackline_cli_test(nonsense_turn_radius_subnormal CODE 65
  ARGS check ${F}/short.yaml --set path.type=waypoints --set "path.points=[[0, 0], [100, 0], [100, 100]]"
       --set path.turn_radius=1e-310
  STDERR_HAS "path.turn_radius: 1e-310 must be 0 or large enough that the fillets' curvature 1/rho is finite")

# ---- check validates as run does, at the key's place --------------------------------------------
foreach(command check run)
  set(out_args)
  if(command STREQUAL run)
    set(out_args --out out)
  endif()
  trackline_cli_test(nonsense_container_slow_shaft_${command} CODE 65
    ARGS ${command} ${F}/container_slow_shaft.yaml ${out_args}
    STDERR_HAS "container_slow_shaft.yaml:7:5: vessel.container.shaft_speed: 0.001 gives no straight-running speed"
    ABSENT out)
endforeach()

# ---- manoeuvre and identify: NaN is not "not given"; a clamped trial says so ---------------------
foreach(option rudder heading execute-at duration)
  trackline_cli_test(nonsense_manoeuvre_${option}_nan CODE 64
    ARGS manoeuvre turning-circle ${F}/short.yaml --${option} nan --out trial
    STDERR_HAS "--${option}" "must be a finite number" ABSENT trial)
endforeach()
trackline_cli_test(nonsense_manoeuvre_rudder_inf CODE 64
  ARGS manoeuvre zigzag ${F}/short.yaml --rudder inf --out trial STDERR_HAS "--rudder" ABSENT trial)
foreach(option sample-time duration)
  trackline_cli_test(nonsense_identify_${option}_nan CODE 64
    ARGS identify ${F}/short.yaml --${option} nan --out fit
    STDERR_HAS "--${option}" "must be a finite number" ABSENT fit)
endforeach()
trackline_cli_test(nonsense_manoeuvre_rudder_clamped CODE 0
  ARGS manoeuvre turning-circle ${F}/short.yaml --set vessel.type=mariner --set disturbance.sine=[] --rudder 80
       --duration 300 --no-figures --out trial
  STDERR_HAS "warning: --rudder 80° is beyond the rudder limit of 40° (vessel.mariner.max_rudder): the trial ran clamped and reached 40°"
  JSON trial/manoeuvre.json JSON_KEYS rudder_deg rudder_reached_deg FILE_HAS "trial/manoeuvre.json=\"rudder_reached_deg\": 39.99")

# ---- a sweep's case warnings: once per key, counted, the cases marked -----------------------------
trackline_cli_test(nonsense_sweep_case_warnings CODE 0
  ARGS sweep sweep_degrees.yaml --jobs 2 --no-figures --out sweep
  COPY ${F}/sweep_degrees.yaml ${F}/sweep_degrees_base.yaml
  STDERR_HAS "warning: initial.psi: a scenario warning in 200 of 200 runs (summary.json \"warnings\" lists the cases)"
             "rad is outside [-pi, pi]: wrapped to"
  FILE_HAS "sweep/summary.json=\"warnings\": {" "sweep/summary.json=\"initial.psi\": {"
           "sweep/summary.json=\"runs\": 200" "sweep/rows.json=\"warnings\":"
  JSON sweep/summary.json JSON_AT warnings/initial.psi JSON_KEYS runs cases)

# ---- --from says whether the replay is identical, and warns on another version --------------------
trackline_cli_test(nonsense_replay_source CODE 0
  ARGS run ${F}/short.yaml --no-figures --out run
  FIXTURES_SETUP nonsense_replay_source)
# Into a new directory (into the recorded one is refused: its manifest.json is the input,
# cli.output_safety.input_is_output). The gnuplot scripts name the directory they were written
# to and are set aside, said so; the data files are compared.
trackline_cli_test(nonsense_replay_identical CODE 0
  ARGS run --from ${P}/nonsense_replay_source/run/manifest.json --out run
  STDERR_HAS "trackline: replay: all 2 data files are identical to those" "recorded (SHA-256) (2 figure files not compared"
  FIXTURES_REQUIRED nonsense_replay_source)
# A manifest of another version whose hashes are not those of the replay (and that lists a
# path outside the directory, which is compared as text and never opened).
trackline_cli_test(nonsense_replay_differs CODE 0
  ARGS run --from ${F}/replay_foreign_version.json --out run
  STDERR_HAS "was written by trackline 0.0.1 (revision 000000000000)" "the replay's outputs may differ"
             "warning: replay: 3 of 3 data files differ from those"
             "(SHA-256): summary.json (not recorded), trajectory.csv, ../../elsewhere.txt (recorded, not written) (2 figure files not compared"
  ABSENT elsewhere.txt ../elsewhere.txt)
