# End-to-end tests of `trackline compare` (docs/cli.md), and of the route and signals figures
# it shares with `trackline run`, through cli/support/expect.cmake like the other CLI tests.

set(TRACKLINE_LAWN_MOWER ${PROJECT_SOURCE_DIR}/scenarios/route-lawn-mower.yaml)
set(TRACKLINE_COMPARE_RECORD_KEYS display_name status itae_we iae_y itae_y final_abs_y final_abs_we tail_max_abs_y
    max_abs_rudder total_rudder_variation switches steps csv)
set(two_controllers compare ${TRACKLINE_LAWN_MOWER} --controllers tlc,fdo-tlc --no-figures
    --set simulation.duration=60 --out out)

# Two controllers: the key indices printed within 100 columns (units below, angles in
# degrees), every index in comparison.md (a column per metric with its unit), results.json, one
# trajectory CSV each, the gnuplot scripts but no rendered figure.
trackline_cli_test(compare_two CODE 0 ARGS ${two_controllers}
  STDOUT_HAS "TLC" "FDO-TLC" "not_converged" "ITAE w_e" "ITAE w_e rad s^2" "RMS rudder deg" "overshoot m"
             "every index in out/comparison.md"
  STDOUT_TABLE_WIDTH 100
  EXISTS out/comparison.md out/results.json out/tlc.csv out/fdo-tlc.csv out/route.gp out/signals.gp
  ABSENT out/ndo-tlc.csv out/los-pid.csv out/route.png out/route.svg out/signals.png out/signals.svg "out/.*"
  FILE_HAS "out/comparison.md=route-lawn-mower" "out/comparison.md=FDO-TLC" "out/comparison.md=tail_max_abs_y"
           "out/comparison.md=total_rudder_variation" "out/comparison.md=switches"
           "out/comparison.md=rad s^2" "out/comparison.md=max_abs_rudder [deg]"
           "out/comparison.md=rms_rudder_rate [deg/s]" "out/route.gp=switch circles" "out/signals.gp=Cross-track error"
  CSV out/tlc.csv CSV_HEADER "${TRACKLINE_CLI_HEADER}" CSV_ROWS 601
  JSON out/results.json JSON_KEYS scenario step duration controllers
  JSON_EQ scenario=route-lawn-mower duration=60.0)
trackline_cli_test(compare_two_results_tlc CODE 0 ARGS ${two_controllers}
  CSV out/fdo-tlc.csv CSV_HEADER "${TRACKLINE_CLI_HEADER}" CSV_ROWS 601
  JSON out/results.json JSON_AT controllers/tlc JSON_KEYS ${TRACKLINE_COMPARE_RECORD_KEYS}
  JSON_EQ display_name=TLC status=not_converged steps=6000 csv=tlc.csv)
trackline_cli_test(compare_two_results_fdo_tlc CODE 0 ARGS ${two_controllers}
  JSON out/results.json JSON_AT controllers/fdo-tlc JSON_KEYS ${TRACKLINE_COMPARE_RECORD_KEYS}
  JSON_EQ display_name=FDO-TLC csv=fdo-tlc.csv)

# With fillets the route figure draws the path as the runner follows it: five straight pieces
# and four 40 m arcs joining them, a point at least every 2 degrees (tests/io/test_route_figure.cpp
# checks the geometry), not the polyline through the waypoints.
trackline_cli_test(compare_route_fillets CODE 0
  ARGS compare ${PROJECT_SOURCE_DIR}/scenarios/route-lawn-mower-fillets.yaml --controllers tlc --no-figures
       --set simulation.duration=20 --out out
  EXISTS out/route.gp ABSENT out/route.png
  FILE_HAS "out/route.gp=waypoint route with 4 fillet arcs, turn radius 40 m" "out/route.gp=waypoints")

# The whole 700 s run follows the last leg on about 1.45 km beyond the last waypoint (as
# WaypointRoute does); the route figure draws the leg on as far as the track went.
trackline_cli_test(compare_route_last_leg_continued CODE 0
  ARGS compare ${TRACKLINE_LAWN_MOWER} --controllers fdo-tlc --no-figures --out out
  EXISTS out/route.gp ABSENT out/route.png
  FILE_HAS "out/route.gp=continued << EOD" "out/route.gp=title 'last leg continued'")

# Without --controllers: every registered controller, in registry order; without --out:
# out/compare-<scenario name>.
trackline_cli_test(compare_default_controllers CODE 0
  ARGS compare ${TRACKLINE_LAWN_MOWER} --no-figures --set simulation.duration=20 --jobs 1
  STDOUT_HAS "TLC" "NDO-TLC" "FDO-TLC" "LOS-PID"
  EXISTS out/compare-route-lawn-mower/tlc.csv out/compare-route-lawn-mower/ndo-tlc.csv
         out/compare-route-lawn-mower/fdo-tlc.csv out/compare-route-lawn-mower/los-pid.csv
         out/compare-route-lawn-mower/comparison.md
  JSON out/compare-route-lawn-mower/results.json JSON_AT controllers/los-pid JSON_KEYS ${TRACKLINE_COMPARE_RECORD_KEYS}
  JSON_EQ display_name=LOS-PID steps=2000)

# Usage errors (64) are found before anything is read or written.
trackline_cli_test(compare_unknown_controller CODE 64
  ARGS compare ${TRACKLINE_LAWN_MOWER} --controllers tlc,fdo-tcl
  STDERR_HAS "--controllers" "'fdo-tcl' is not one of tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid" "did you mean 'fdo-tlc'?"
  ABSENT out)
trackline_cli_test(compare_unknown_controller_out CODE 64
  ARGS compare ${TRACKLINE_LAWN_MOWER} --controllers pid --out out
  STDERR_HAS "'pid' is not one of" ABSENT out)
trackline_cli_test(compare_duplicate_controller CODE 64
  ARGS compare ${TRACKLINE_LAWN_MOWER} --controllers tlc,tlc --out out STDERR_HAS "'tlc' is named twice" ABSENT out)
trackline_cli_test(compare_bad_jobs CODE 64 ARGS compare ${TRACKLINE_LAWN_MOWER} --jobs 0 --out out
  STDERR_HAS "--jobs" ABSENT out)
trackline_cli_test(compare_bad_set CODE 65 ARGS compare ${TRACKLINE_LAWN_MOWER} --set vessel.T=-1 --out out
  STDERR_HAS "vessel.T" ABSENT out)
trackline_cli_test(help_compare CODE 0 ARGS compare --help
  STDOUT_HAS "Usage" "trackline compare" "--controllers" "--no-figures" "Exit codes")

# Figures: without gnuplot the scripts are written and stderr says how to render them; with
# it, the PNG and SVG of both figures, for compare and for run.
trackline_cli_test(compare_without_gnuplot CODE 0 PATH_ENV /nonexistent
  ARGS compare ${TRACKLINE_LAWN_MOWER} --controllers tlc --set simulation.duration=20 --out out
  STDERR_HAS "gnuplot not found: figures not rendered" "gnuplot out/route.gp"
  EXISTS out/route.gp out/signals.gp ABSENT out/route.png out/signals.svg "out/.*")
trackline_cli_test(run_no_figures CODE 0 ARGS run ${TRACKLINE_CLI_FIXTURES}/short.yaml --no-figures --out out
  EXISTS out/trajectory.csv out/summary.json out/route.gp out/signals.gp ABSENT out/route.png out/signals.svg "out/.*")
if(TRACKLINE_GNUPLOT)
  trackline_cli_test(compare_figures CODE 0 LOOSE_STDERR
    ARGS compare ${TRACKLINE_LAWN_MOWER} --controllers tlc,fdo-tlc --set simulation.duration=60 --out out
    EXISTS out/route.png out/route.svg out/signals.png out/signals.svg ABSENT "out/.*"
    FILE_HAS "out/route.svg=FDO-TLC" "out/route.svg=waypoints" "out/signals.svg=TLC")
  trackline_cli_test(run_figures CODE 0 LOOSE_STDERR ARGS run ${TRACKLINE_CLI_FIXTURES}/short.yaml --out out
    EXISTS out/route.png out/route.svg out/signals.png out/signals.svg ABSENT "out/.*"
    FILE_HAS "out/route.svg=track line")
endif()
