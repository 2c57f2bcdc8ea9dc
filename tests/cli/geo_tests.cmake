# Geographic routes (docs/scenario-format.md, "Geographic routes"; model.md M88): routes that
# GPSBabel and GDAL's ogr2ogr write are read by trackline, trackline's GeoJSON and GPX are read
# back by ogrinfo, ogr2ogr and gpsbabel with the same coordinates (1 mm), bad route files are
# invalid scenarios at their line and column, and the Trondheim harbour route runs with every
# controller. The tools are found when the tests are configured (the Makefile's TEST_PACKAGES:
# gpsbabel, gdal-bin); a machine without them configures with -DTRACKLINE_GEO_TOOL_TESTS=OFF.

set(F ${TRACKLINE_CLI_FIXTURES})
set(H ${PROJECT_SOURCE_DIR}/scenarios/harbour-trondheim-otter.yaml)

# ---- bad route files: exit 65 at the file's line and column ------------------------------
trackline_cli_test(geo_malformed_gpx CODE 65 ARGS check ${F}/geo/route-file.yaml --set path.file=malformed.gpx
  STDERR_HAS "geo/malformed.gpx:5:5: malformed XML: Start-end tags mismatch")
trackline_cli_test(geo_missing_lat CODE 65 ARGS check ${F}/geo/route-file.yaml
  STDERR_HAS "geo/missing-lat.rtz:5:22: <waypoint> 2 <position>: missing attribute 'lat'")
trackline_cli_test(geo_missing_file CODE 66 LOOSE_STDERR ARGS check ${F}/geo/route-file.yaml --set path.file=none.gpx
  STDERR_HAS "cannot read route" "none.gpx")
trackline_cli_test(geo_file_and_points CODE 65 ARGS check ${F}/geo/route-file.yaml --set "path.points=[[1, 2], [3, 4]]"
  STDERR_HAS "path.points: the waypoints are given twice, here and by path.file")

# ---- the harbour route, inline, as GPX and as RTZ ------------------------------------------
# check resolves the geodetic route into frame ned (the shipped GPX and RTZ copies of the route
# give the same points: geo_tools_routes_in).
trackline_cli_test(geo_harbour_check CODE 0 LOOSE_STDERR ARGS check ${H}
  STDOUT_HAS "frame: ned" "63.448, 10.41" "891.7893268596556, -498.80800822498804")
# Every registered controller (no --controllers) on the harbour route, a short stretch of it:
# compare exits 1 if any run has a numerical fault (a non-finite state).
trackline_cli_test(geo_harbour_every_controller CODE 0 LOOSE_STDERR
  ARGS compare ${H} --set simulation.duration=40 --no-figures --out out
  STDOUT_HAS "tracks.geojson,tracks.gpx"
  EXISTS out/tracks.geojson out/tracks.gpx out/results.json out/alos-pid.csv out/fdo-tlc.csv)

# ---- GPSBabel and GDAL/OGR --------------------------------------------------------------
option(TRACKLINE_GEO_TOOL_TESTS "Test the geographic routes against gpsbabel and ogr2ogr (Debian gpsbabel, gdal-bin)" ON)
if(TRACKLINE_GEO_TOOL_TESTS)
  find_program(TRACKLINE_GPSBABEL gpsbabel)
  find_program(TRACKLINE_OGR2OGR ogr2ogr)
  find_program(TRACKLINE_OGRINFO ogrinfo)
  if(NOT TRACKLINE_GPSBABEL OR NOT TRACKLINE_OGR2OGR OR NOT TRACKLINE_OGRINFO)
    message(FATAL_ERROR "gpsbabel, ogr2ogr or ogrinfo not found (Debian gpsbabel, gdal-bin: `make test-deps`); "
                        "configure with -DTRACKLINE_GEO_TOOL_TESTS=OFF to leave these tests out")
  endif()
  if(NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  foreach(case routes_in outputs_out)
    add_test(NAME cli.geo_tools_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/geo_interop.py ${case}
                     $<TARGET_FILE:trackline_cli> ${TRACKLINE_GPSBABEL} ${TRACKLINE_OGR2OGR} ${TRACKLINE_OGRINFO}
                     ${PROJECT_SOURCE_DIR} ${TRACKLINE_CLI_WORK}/geo_tools_${case})
    set_tests_properties(cli.geo_tools_${case} PROPERTIES LABELS cli ENVIRONMENT TRACKLINE_CHECK_INVARIANTS=1)
  endforeach()
endif()
