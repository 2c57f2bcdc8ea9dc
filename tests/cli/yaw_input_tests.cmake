# One command for every vessel (issue 23 requirement 3; docs/vessels.md, "The yaw input"): the
# Otter's outputs name its yaw moment tau_N [N m] where a ship's name the rudder [rad], its
# rudder section is refused, and the manoeuvre trials and identify run in its yaw moment.
# The ships' names are the other files' tests (cli_tests.cmake, vessel_tests.cmake).
set(F ${TRACKLINE_CLI_FIXTURES})
set(OTTER ${PROJECT_SOURCE_DIR}/scenarios/otter-simotter-alos.yaml)
set(TRACKLINE_CLI_OTTER_HEADER
    "t_s,x_m,y_m,psi_rad,r_rad_s,cross_track_m,yaw_moment_n_m,yaw_moment_command_n_m,we_rad,we_nominal_rad,eta_rad_s2,eta_hat_rad_s2,along_track_m,path_tangent_rad,curvature_1_m,segment,course_rad,speed_m_s,yaw_moment_actual_n_m")

trackline_cli_test(yaw_input_otter_run CODE 0
  ARGS run ${OTTER} --set simulation.duration=20 --no-figures --format both --out out
  STDOUT_HAS "max |yaw moment|" "yaw moment variation" " N m"
  EXISTS out/trajectory.csv out/trajectory.mat out/summary.json out/signals.gp
  CSV out/trajectory.csv CSV_HEADER "${TRACKLINE_CLI_OTTER_HEADER}"
  JSON out/summary.json JSON_KEYS max_abs_yaw_moment total_yaw_moment_variation
  FILE_HAS "out/signals.gp=set title 'Yaw moment'" "out/signals.gp=set ylabel 'τ_N [N m]'"
           "out/signals.gp=:($7) with lines" "out/signals.gp=speed and yaw moment")
trackline_cli_test(yaw_input_otter_compare CODE 0
  ARGS compare ${OTTER} --controllers alos-pid,ilos-pid --set simulation.duration=20 --no-figures --out out
  STDOUT_HAS "RMS yaw moment" "RMS yaw moment N m"
  FILE_HAS "out/comparison.md=max_abs_yaw_moment [N m]" "out/comparison.md=total_yaw_moment_variation [N m]"
  CSV out/alos-pid.csv CSV_HEADER "${TRACKLINE_CLI_OTTER_HEADER}"
  JSON out/results.json JSON_AT controllers/alos-pid JSON_KEYS max_abs_yaw_moment total_yaw_moment_variation)
# The rudder section bounds an angle: for the Otter it is refused, naming the key (exit 65 as
# every invalid scenario), and 20 draws no "write `20 deg`" suggestion (the vessel's rule comes first).
trackline_cli_test(yaw_input_otter_rudder_angle_refused CODE 65
  ARGS run ${OTTER} --set rudder.max_angle=20 --out out
  STDERR_HAS "rudder.max_angle: 20 is a bound on a rudder angle [rad]" "yaw moment tau_N [N m]"
             "leave the rudder section out"
  ABSENT out)
trackline_cli_test(yaw_input_otter_rudder_rate_refused CODE 65
  ARGS check ${OTTER} --set rudder.max_rate=0.2
  STDERR_HAS "rudder.max_rate: 0.2 is a bound on a rudder rate [rad/s]")

# The trials in the Otter's yaw moment: docs/vessels.md's turning circle at 20 N m.
trackline_cli_test(yaw_input_otter_turning_circle CODE 0
  ARGS manoeuvre turning-circle ${OTTER} --set environment.current.speed=0 --duration 300 --no-figures --out out
  STDOUT_HAS "turning-circle of the otter vessel, yaw moment 20 N m" "steady turning radius U/|r|                              6.4 m"
             "11.246 °/s"
  CSV out/manoeuvre.csv CSV_HEADER "t_s,x_m,y_m,psi_rad,r_rad_s,speed_m_s,course_rad,yaw_moment_command_n_m,yaw_moment_actual_n_m"
  JSON out/manoeuvre.json JSON_EQ vessel=otter yaw_moment_n_m=20.0
  FILE_HAS "out/signals.gp=set ylabel 'τ_N [N m]'" "out/track.gp=yaw moment 20 N m to starboard")
trackline_cli_test(yaw_input_otter_zigzag CODE 0
  ARGS manoeuvre zigzag ${OTTER} --set environment.current.speed=0 --yaw-moment 20 --duration 60 --no-figures --out out
  STDOUT_HAS "yaw moment 20 N m, heading change 10°" "first overshoot angle"
  FILE_HAS "out/zigzag.gp=zig-zag 20 N m/10°" "out/zigzag.gp=set y2label 'τ_N [N m]'" "out/zigzag.gp=axes x1y2"
           "out/zigzag.gp=the yaw moment is reversed")
trackline_cli_test(yaw_input_otter_refuses_rudder_flag CODE 64
  ARGS manoeuvre turning-circle ${OTTER} --rudder 35 --out out
  STDERR_HAS "--rudder: is a rudder angle [deg], and vessel.type otter is steered by its yaw moment [N m]: give --yaw-moment NM"
  ABSENT out)
trackline_cli_test(yaw_input_ship_refuses_yaw_moment_flag CODE 64
  ARGS manoeuvre turning-circle ${F}/short.yaml --yaw-moment 20 --out out
  STDERR_HAS "--yaw-moment" "give --rudder DEG" ABSENT out)
# identify fits the design model in the yaw moment: K in (rad/s)/(N m) (docs/vessels.md).
trackline_cli_test(yaw_input_otter_identify CODE 0
  ARGS identify ${OTTER} --set environment.current.speed=0 --out out
  STDOUT_HAS "Nomoto model of the otter vessel" "rad/(s N m)" "tau_N offset"
  FILE_HAS "out/model.yaml=K: 0.00972" "out/model.yaml=# rad/(s N m)" "out/model.yaml=T: 0.4715")
