# Tick labels that never overlap (issue 25, requirement 3): every shipped scenario's route
# figure, a very narrow and a very wide route, the Mariner's signals and turning circle,
# rendered to SVG and checked by support/tick_labels.py with the bounds of output/plot.hpp
# (docs/cli.md, "Figures"). Each renders only the figures it checks, from --no-figures data.
find_program(TRACKLINE_LAYOUT_GNUPLOT gnuplot)
if(NOT TRACKLINE_LAYOUT_GNUPLOT)
  return()
endif()
set(checker ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/tick_labels.py)
function(trackline_tick_label_test name args figures)
  list(JOIN args "|" joined_args)
  list(JOIN figures "|" joined_figures)
  add_test(NAME cli.tick_labels.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${TRACKLINE_CLI_WORK}/tick_labels_${name}
                   -DARGS=${joined_args} -DFIGURES=${joined_figures} -DGNUPLOT=${TRACKLINE_LAYOUT_GNUPLOT}
                   -DPYTHON=/usr/bin/python3 -DCHECKER=${checker}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/tick_label_check.cmake)
  set_tests_properties(cli.tick_labels.${name} PROPERTIES LABELS cli)
endfunction()

file(GLOB shipped CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${shipped})
  get_filename_component(stem ${scenario} NAME_WE)
  if(stem MATCHES "^sweep-")  # sweep specs, not scenarios
    continue()
  endif()
  # The ship's signals too (its five panels, the speed among them); the others' route only.
  if(stem STREQUAL "ship-mariner-sea")
    trackline_tick_label_test(${stem} "run;${scenario}" "route;signals")
  else()
    trackline_tick_label_test(${stem} "run;${scenario}" route)
  endif()
endforeach()
# The Mariner as its scenario suggests running it, compared (three controllers of the six, to keep
# it cheap), 1800 s: its route figure's x labels were 3.6 px too close (tick_labels_detects_overlap
# below keeps that figure's axis); and its turning circle, heading steps and zig-zag.
trackline_tick_label_test(mariner_compare
                          "compare;${PROJECT_SOURCE_DIR}/scenarios/ship-mariner-sea.yaml;--controllers;tlc,fdo-tlc,los-pid"
                          route)
trackline_tick_label_test(mariner_turning_circle
                          "manoeuvre;turning-circle;${PROJECT_SOURCE_DIR}/scenarios/ship-mariner-sea.yaml" "track;signals")
trackline_tick_label_test(mariner_heading_steps
                          "manoeuvre;heading-steps;${PROJECT_SOURCE_DIR}/scenarios/ship-mariner-sea.yaml" heading)
trackline_tick_label_test(mariner_zigzag "manoeuvre;zigzag;${PROJECT_SOURCE_DIR}/scenarios/ship-mariner-sea.yaml" zigzag)
# 10 m x 20 km along north, and across east: the aspect clamped to 1:3 and 3:1, the short axis padded.
set(F ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures)
trackline_tick_label_test(narrow_route "run;${F}/route_narrow.yaml" "route;signals")
trackline_tick_label_test(wide_route "run;${F}/route_wide.yaml" route)

# The checker fails on the x axis of the Mariner's route figure before issue 25 (compare,
# 1200 x 900, equal scale from x = -1000 to 6000 m over 333 px: " 1000" every 47.6 px).
add_test(NAME cli.tick_labels_detects_overlap COMMAND /usr/bin/python3 ${checker} ${F}/tick_labels_overlap.svg)
set_tests_properties(cli.tick_labels_detects_overlap PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "tick labels .1000. and .2000. on the horizontal axis at 756.3 are -3.6 px apart")
