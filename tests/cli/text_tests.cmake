# Messages and text, round three (issue 21, item 6; docs/reliability.md section 20): the ships'
# messages name keys that exist, the servo's step bound blames the key set last, identify's
# --sample-time is a usage error that names the option, and user text in a figure is drawn
# as written (gnuplot's noenhanced), not as enhanced-mode subscripts.

set(F ${TRACKLINE_CLI_FIXTURES})
set(S ${PROJECT_SOURCE_DIR}/scenarios)

# ---- the ships' keys, and the key a step bound blames --------------------------------------
# The servo's pole 1/T_delta = 100 1/s bounds the step at 0.028 s, below the file's 0.05 s:
# the later --set is what made it too large (it named vessel.rudder_time_constant, which does
# not exist, and so blamed simulation.step).
trackline_cli_test(text_servo_blames_mariner_key CODE 65
  ARGS run ${S}/ship-mariner-sea.yaml --set vessel.mariner.rudder_time_constant=0.01 --out out
  STDERR_HAS "--set vessel.mariner.rudder_time_constant=0.01: vessel.mariner.rudder_time_constant: gives an RK4 step bound below simulation.step = 0.05 s"
             "the Mariner's rudder servo 1/T_delta (vessel.mariner.rudder_time_constant)"
  ABSENT out)
trackline_cli_test(text_servo_blames_container_key CODE 65
  ARGS run ${S}/ship-mariner-sea.yaml --set vessel.type=container --set vessel.container.rudder_time_constant=0.01
       --out out
  STDERR_HAS "--set vessel.container.rudder_time_constant=0.01: vessel.container.rudder_time_constant: gives an RK4 step bound below simulation.step = 0.05 s"
             "(vessel.container.rudder_time_constant)"
  ABSENT out)
# A step set after the servo is the step's fault.
trackline_cli_test(text_servo_then_step_blames_step CODE 65
  ARGS run ${S}/ship-mariner-sea.yaml --set vessel.mariner.rudder_time_constant=0.5 --set simulation.step=1.6 --out out
  STDERR_HAS "--set simulation.step=1.6: simulation.step:" "(vessel.mariner.rudder_time_constant)"
  ABSENT out)
trackline_cli_test(text_container_shaft_speed_key CODE 65
  ARGS run ${S}/ship-mariner-sea.yaml --set vessel.type=container --set vessel.container.shaft_speed=0.001 --out out
  STDERR_HAS "vessel.container.shaft_speed" "gives no straight-running speed")

# ---- identify --sample-time: a usage error (64) that names the option ---------------------
foreach(value 0.015 -1 0)
  trackline_cli_test(text_identify_sample_time_${value} CODE 64
    ARGS identify ${F}/short.yaml --sample-time ${value} --out out
    STDERR_HAS "--sample-time: " "must be a whole multiple >= 1 of simulation.step = 0.01 s"
    ABSENT out)
endforeach()
# Not a number at all: refused by the option's own check (finite_number, as every numeric
# option of manoeuvre and identify), before the scenario is read.
foreach(value nan inf)
  trackline_cli_test(text_identify_sample_time_${value} CODE 64
    ARGS identify ${F}/short.yaml --sample-time ${value} --out out
    STDERR_HAS "--sample-time: must be a finite number, not '${value}'"
    ABSENT out)
endforeach()

# ---- user text in figures: drawn as written -------------------------------------------------
# With gnuplot's enhanced text "my_route_v2" was drawn as my, subscript r, oute, subscript v, 2:
# the SVG then holds the name split into pieces, never the whole name.
find_program(TRACKLINE_TEXT_GNUPLOT gnuplot)
if(TRACKLINE_TEXT_GNUPLOT)
  trackline_cli_test(text_figure_title_noenhanced CODE 0
    ARGS run ${F}/short.yaml --set name=my_route_v2 --set simulation.duration=5 --out out
    FILE_HAS "out/route.svg=my_route_v2: route and tracks" "out/signals.svg=my_route_v2: w_e, cross-track error"
             "out/route.gp=noenhanced")
  trackline_cli_test(text_manoeuvre_title_noenhanced CODE 0
    ARGS manoeuvre zigzag ${F}/short.yaml --set name=my_route_v2 --set disturbance.sine=[] --duration 60 --out out
    FILE_HAS "out/zigzag.svg=my_route_v2: zig-zag")
endif()

# ---- the docs' waypoints: set by --set and a sweep's set, not by a grid ---------------------
trackline_cli_test(text_points_set_one_point CODE 0
  ARGS check ${S}/route-lawn-mower.yaml --set "path.points[1]=[600, 0]"
  STDOUT_HAS "points: [[0, 0], [600, 0], [600, 150]")
trackline_cli_test(text_points_grid_refused CODE 65
  ARGS sweep ${F}/sweep_points_grid.yaml --out out
  STDERR_HAS "sweep_points_grid.yaml:6:3: grid.path.points: is a point or a list of points, which a sweep's grid and draws do not vary: give it whole in the sweep's set (or with --set)"
  ABSENT out)
