# The ship models and the vessel-only commands end to end (docs/vessels.md): manoeuvre and
# identify, and a ship scenario that lacks a design model.
set(F ${TRACKLINE_CLI_FIXTURES})
set(W ${TRACKLINE_CLI_WORK})

# The turning circle writes the trajectory, the indices and the scripts of its two figures,
# which read the trajectory and draw the indices (with --no-figures nothing is rendered).
trackline_cli_test(manoeuvre_turning_circle_mariner CODE 0
  ARGS manoeuvre turning-circle ${F}/short.yaml --set vessel.type=mariner --set disturbance.sine=[] --duration 300
       --no-figures --out out
  STDOUT_HAS "turning-circle of the mariner vessel" "advance at 90°" "tactical diameter" "out/{track,signals}.gp"
  EXISTS out/manoeuvre.csv out/manoeuvre.json out/track.gp out/signals.gp
  ABSENT "out/.*" out/track.png out/track.svg out/signals.png out/signals.svg
  FILE_HAS "out/track.gp=out/manoeuvre.csv'" "out/signals.gp=out/manoeuvre.csv'" "out/track.gp=set size ratio -1"
           "out/track.gp=xlabel 'y, east [m]'" "out/track.gp=advance 566" "out/track.gp=transfer 420.2 m"
           "out/track.gp=tactical diameter 1029.1 m" "out/signals.gp=Yaw rate" "out/signals.gp=Rudder angle"
  CSV out/manoeuvre.csv CSV_HEADER "t_s,x_m,y_m,psi_rad,r_rad_s,speed_m_s,course_rad,rudder_command_rad,rudder_angle_rad"
  CSV_ROWS 601
  JSON out/manoeuvre.json JSON_EQ vessel=mariner manoeuvre=turning-circle rudder_deg=35.0 execute_time_s=10.0)
# The zig-zag's one figure: heading change and rudder over time, the overshoots marked.
trackline_cli_test(manoeuvre_zigzag_container CODE 0
  ARGS manoeuvre zigzag ${F}/short.yaml --set vessel.type=container --set disturbance.sine=[] --rudder 10 --duration 200
       --no-figures --out out
  STDOUT_HAS "zigzag of the container vessel" "first overshoot angle" "out/zigzag.gp"
  EXISTS out/manoeuvre.json out/zigzag.gp ABSENT "out/.*" out/zigzag.png out/zigzag.svg out/track.gp out/signals.gp
  FILE_HAS "out/zigzag.gp=out/manoeuvre.csv'" "out/zigzag.gp=1st overshoot 3.4" "out/zigzag.gp=2nd overshoot"
           "out/zigzag.gp=rudder angle δ")
# 60 s of the Mariner's turn reaches no 90°: the indices are null, not 0, and the figures
# draw the track without them (rendered when gnuplot is on PATH: every stderr line is
# trackline's, so gnuplot warned of nothing).
trackline_cli_test(manoeuvre_not_reached CODE 0
  ARGS manoeuvre turning-circle ${F}/short.yaml --set vessel.type=mariner --set disturbance.sine=[] --duration 60 --out out
  STDOUT_HAS "(not reached)" EXISTS out/track.gp ABSENT "out/.*"
  JSON out/manoeuvre.json JSON_AT indices JSON_NULL advance_m tactical_diameter_m)
# Without gnuplot the scripts are written and stderr says how to render them (exit 0).
trackline_cli_test(manoeuvre_without_gnuplot CODE 0 PATH_ENV /nonexistent
  ARGS manoeuvre zigzag ${F}/short.yaml --set disturbance.sine=[] --duration 60 --out out
  STDERR_HAS "gnuplot not found: figures not rendered; install gnuplot-nox and run: gnuplot out/zigzag.gp"
  EXISTS out/manoeuvre.csv out/manoeuvre.json out/zigzag.gp ABSENT out/zigzag.png out/zigzag.svg "out/.*")
if(TRACKLINE_FALSE)
  # A gnuplot that fails costs only the figures (issue 12, item 3): the trial's data and
  # scripts are written, exit 69.
  trackline_cli_test(manoeuvre_gnuplot_fails CODE 69 PATH_ENV ${CMAKE_CURRENT_BINARY_DIR}/cli-failing-gnuplot
    ARGS manoeuvre turning-circle ${F}/short.yaml --set disturbance.sine=[] --duration 60 --out out
    STDERR_HAS "figure not rendered: gnuplot failed on out/"
    EXISTS out/manoeuvre.csv out/manoeuvre.json out/track.gp out/signals.gp
    ABSENT out/track.png out/track.svg "out/.*")
endif()
if(TRACKLINE_GNUPLOT)
  trackline_cli_test(manoeuvre_turning_circle_figures CODE 0
    ARGS manoeuvre turning-circle ${F}/short.yaml --set vessel.type=mariner --set disturbance.sine=[] --duration 300 --out out
    STDOUT_HAS "out/{track,signals}.{png,svg}"
    EXISTS out/track.png out/track.svg out/signals.png out/signals.svg ABSENT "out/.*"
    FILE_HAS "out/track.svg=tactical diameter 1029.1 m" "out/track.svg=original course" "out/signals.svg=Yaw rate")
  trackline_cli_test(manoeuvre_zigzag_figures CODE 0
    ARGS manoeuvre zigzag ${F}/short.yaml --set vessel.type=mariner --set disturbance.sine=[] --duration 200 --out out
    EXISTS out/zigzag.png out/zigzag.svg ABSENT "out/.*" FILE_HAS "out/zigzag.svg=1st overshoot 4.90°")
endif()
trackline_cli_test(help_manoeuvre CODE 0 ARGS manoeuvre --help
  STDOUT_HAS "Usage" "trackline manoeuvre" "--no-figures" "track.gp" "zigzag.gp" "Exit codes")
trackline_cli_test(manoeuvre_bad_rudder CODE 65
  ARGS manoeuvre turning-circle ${F}/short.yaml --rudder 0 --out out
  STDERR_HAS "manoeuvre.rudder" ABSENT out)
trackline_cli_test(manoeuvre_unknown_trial CODE 64 ARGS manoeuvre spiral ${F}/short.yaml STDERR_HAS "spiral")
# On the paper's Nomoto vessel a 10/10 zig-zag sampled every step gives back its K and T.
trackline_cli_test(identify_nomoto CODE 0 LOOSE_STDERR
  ARGS identify ${F}/short.yaml --set disturbance.sine=[] --out out
  STDOUT_HAS "K             0.707" "T             0.332" EXISTS out/model.yaml
  FILE_HAS "out/model.yaml=controller:" "out/model.yaml=    K: 0.707")
# The paper's case-2 sea (0.2 sin(0.1 t) rad/s²) drives the zig-zag: the fit lands at T < 0,
# which is reported and not written.
trackline_cli_test(identify_no_valid_model CODE 1 LOOSE_STDERR
  ARGS identify ${F}/short.yaml --out out
  STDERR_HAS "the fitted model is no valid design model" ABSENT out/model.yaml)
trackline_cli_test(ship_needs_design_model CODE 65
  ARGS run ${F}/short.yaml --set vessel.type=mariner --out out
  STDERR_HAS "controller.model: is required when vessel.type is mariner" ABSENT out/summary.json)

# ---- the practitioner's loop (scenarios/ship-mariner-sea.yaml, docs/vessels.md) -----------
# Every controller follows the route on the Mariner in current, waves and noise at 10 Hz, and
# the seeded sea gives the same bytes whatever the thread count (requirement 9).
set(SHIP_SEA ${PROJECT_SOURCE_DIR}/scenarios/ship-mariner-sea.yaml)
trackline_cli_test(ship_sea_compare_jobs1 CODE 0
  ARGS compare ${SHIP_SEA} --jobs 1 --no-figures --out out FIXTURES_SETUP cli_ship_sea
  STDOUT_HAS "TLC" "NDO-TLC" "FDO-TLC" "LOS-PID" "ILOS-PID" EXISTS out/results.json out/ilos-pid.csv)
trackline_cli_test(ship_sea_compare_jobs2 CODE 0
  ARGS compare ${SHIP_SEA} --jobs 2 --no-figures --out out FIXTURES_REQUIRED cli_ship_sea
  SAME out/results.json=${W}/ship_sea_compare_jobs1/out/results.json
       out/fdo-tlc.csv=${W}/ship_sea_compare_jobs1/out/fdo-tlc.csv)
trackline_cli_test(ship_current_sweep_jobs1 CODE 0
  ARGS sweep ${PROJECT_SOURCE_DIR}/scenarios/sweep-mariner-current.yaml --jobs 1 --no-figures --out out
  FIXTURES_SETUP cli_ship_sweep STDOUT_HAS "64 cases x 5 controllers")
trackline_cli_test(ship_current_sweep_jobs2 CODE 0
  ARGS sweep ${PROJECT_SOURCE_DIR}/scenarios/sweep-mariner-current.yaml --jobs 2 --no-figures --out out
  FIXTURES_REQUIRED cli_ship_sweep
  SAME out/cases.csv=${W}/ship_current_sweep_jobs1/out/cases.csv out/summary.json=${W}/ship_current_sweep_jobs1/out/summary.json)

# The Otter in a sweep (issue 23 requirement 9): payload x current, every controller, the same
# bytes on one thread and two.
set(OTTER_SWEEP ${PROJECT_SOURCE_DIR}/scenarios/sweep-otter-payload.yaml)
# Its yaw-input metrics are named for the yaw moment [N m], shard.json records it for merge.
trackline_cli_test(otter_payload_sweep_jobs1 CODE 0
  ARGS sweep ${OTTER_SWEEP} --jobs 1 --no-figures --out out
  FIXTURES_SETUP cli_otter_sweep STDOUT_HAS "6 cases x 6 controllers" EXISTS out/cases.csv
  FILE_HAS "out/cases.csv=max_abs_yaw_moment,total_yaw_moment_variation"
  JSON out/shard.json JSON_EQ yaw_input=yaw_moment)
trackline_cli_test(otter_payload_sweep_jobs2 CODE 0
  ARGS sweep ${OTTER_SWEEP} --jobs 2 --no-figures --out out
  FIXTURES_REQUIRED cli_otter_sweep
  SAME out/cases.csv=${W}/otter_payload_sweep_jobs1/out/cases.csv out/summary.json=${W}/otter_payload_sweep_jobs1/out/summary.json)

# The PID heading autopilot's steps (docs/vessels.md, "Heading steps"): SIMotter's mode 1 on
# its shipped scenario, shortened; the references in the CSV, one object per step in the JSON.
set(HEADING ${PROJECT_SOURCE_DIR}/scenarios/otter-simotter-heading.yaml)
trackline_cli_test(manoeuvre_heading_steps_otter CODE 0
  ARGS manoeuvre heading-steps ${HEADING} --step 10:0 --step 40:-90 --duration 70 --out out
  STDOUT_HAS "heading-steps of the otter vessel, 2 steps of the PID autopilot on the yaw moment" "step 2"
             "rise time, 10 % to 90 % of the change" "settling time (within ±1° of ψ_ref)"
  EXISTS out/manoeuvre.csv out/manoeuvre.json out/heading.gp
  CSV out/manoeuvre.csv CSV_HEADER "t_s,x_m,y_m,psi_rad,r_rad_s,speed_m_s,course_rad,yaw_moment_command_n_m,yaw_moment_actual_n_m,psi_ref_rad,psi_d_rad"
  JSON out/manoeuvre.json JSON_EQ vessel=otter manoeuvre=heading-steps duration_s=70.0
  FILE_HAS "out/heading.gp=reference model ψ_d" "out/heading.gp=set arrow 2 from first 40")
trackline_cli_test(manoeuvre_heading_steps_json CODE 0
  ARGS manoeuvre heading-steps ${HEADING} --step 10:0 --duration 40 --no-figures --out out
  JSON out/manoeuvre.json JSON_AT indices/steps/0 JSON_EQ time_s=10.0 to_deg=0.0
  JSON_KEYS from_deg rise_time_s time_to_90_percent_s overshoot_deg settling_time_s max_tracking_error_deg max_yaw_moment_n_m)
# Without --step: one step of --heading from the initial heading at --execute-at; a ship needs
# controller.model for the PID.
trackline_cli_test(manoeuvre_heading_steps_default_step CODE 0
  ARGS manoeuvre heading-steps ${HEADING} --heading 20 --execute-at 5 --duration 30 --no-figures --out out
  STDOUT_HAS "1 step of the PID autopilot" "110.000 °"
  JSON out/manoeuvre.json JSON_AT indices/steps/0 JSON_EQ time_s=5.0)
trackline_cli_test(manoeuvre_heading_steps_ship_needs_model CODE 65
  ARGS manoeuvre heading-steps ${F}/short.yaml --set vessel.type=mariner --set disturbance.sine=[] --out out
  STDERR_HAS "controller.model" "is required by the heading-steps trial" ABSENT out)
trackline_cli_test(manoeuvre_heading_steps_bad_step CODE 64
  ARGS manoeuvre heading-steps ${HEADING} --step 10 --out out
  STDERR_HAS "--step" "is not T:DEG" ABSENT out)
trackline_cli_test(manoeuvre_heading_steps_unordered CODE 65
  ARGS manoeuvre heading-steps ${HEADING} --step 20:0 --step 10:5 --out out
  STDERR_HAS "manoeuvre.steps[1].time" "later than the step before it" ABSENT out)
trackline_cli_test(manoeuvre_heading_steps_refuses_amplitude CODE 64
  ARGS manoeuvre heading-steps ${HEADING} --yaw-moment 20 --out out
  STDERR_HAS "--yaw-moment" "give --step T:DEG" ABSENT out)
trackline_cli_test(manoeuvre_step_refused_in_open_loop_trials CODE 64
  ARGS manoeuvre zigzag ${HEADING} --step 10:0 --out out
  STDERR_HAS "--step" "heading-steps trial's" ABSENT out)

# merge reads the yaw moment's names back from shard.json; a case on a rudder-steered vessel in
# the Otter's sweep is invalid (one column, one unit), its reason naming vessel.type.
trackline_cli_test(otter_sweep_merge_keeps_the_names CODE 0
  ARGS merge ${W}/otter_payload_sweep_jobs1/out --out merged
  FIXTURES_REQUIRED cli_otter_sweep
  SAME merged/cases.csv=${W}/otter_payload_sweep_jobs1/out/cases.csv)
trackline_cli_test(otter_sweep_refuses_a_rudder_case CODE 1
  ARGS sweep ${F}/sweep_mixed_yaw_inputs.yaml --jobs 1 --no-figures --out out
  FILE_HAS "out/cases.csv=vessel.type: is nomoto, steered by its rudder angle [rad]"
           "out/cases.csv=max_abs_yaw_moment")
