# End-to-end tests of `trackline report DIR` (docs/cli.md): a run, a compare (without its
# SVGs, so report renders the gnuplot scripts itself) and a sweep directory become one HTML
# page each, which headless Chromium then renders (cli/support/browser_check.cmake): a
# 1280 x 2000 screenshot that is not blank, the figures as <svg> elements in its DOM, nothing
# loaded from elsewhere and no console message. Two control pages show that the browser
# check fails when it should. Bad input: exit 66 or 65 naming the directory or file.

set(F ${TRACKLINE_CLI_FIXTURES})
set(W ${TRACKLINE_CLI_WORK})
set(report_dirs FIXTURES_SETUP cli_report_dirs)
set(needs_report_dirs FIXTURES_REQUIRED cli_report_dirs)

# ---- the directories to report on -------------------------------------------------------
trackline_cli_test(report_dir_run CODE 0 ARGS run ${F}/short.yaml --out out ${report_dirs}
  EXISTS out/route.svg out/signals.svg)
trackline_cli_test(report_dir_compare CODE 0
  ARGS compare ${PROJECT_SOURCE_DIR}/scenarios/route-lawn-mower.yaml --controllers tlc,fdo-tlc --no-figures
       --set simulation.duration=30 --out out ${report_dirs}
  EXISTS out/route.gp ABSENT out/route.svg)
trackline_cli_test(report_dir_sweep CODE 0 ARGS sweep ${F}/sweep_mc.yaml --jobs 2 --out out ${report_dirs}
  EXISTS out/itae.svg out/cases.csv)
trackline_cli_test(report_dir_run_mat CODE 0 ARGS run ${F}/short.yaml --format mat --out out ${report_dirs}
  ABSENT out/route.gp)

# ---- the pages: each copies its directory, so the reports do not touch one another -------
set(report_pages FIXTURES_SETUP cli_report_pages)
trackline_cli_test(report_run CODE 0 COPY ${W}/report_dir_run/out ARGS report out ${needs_report_dirs}
  ${report_pages}
  STDOUT_HAS "wrote out/report.html (2 of 2 figures, the manifest)"
  EXISTS out/report.html ABSENT "out/.*"
  FILE_HAS "out/report.html=<!DOCTYPE html>" "out/report.html=Run: cli-short" "out/report.html=itae_we"
           "out/report.html=rad s^2" "out/report.html=id=\"figure-route\"" "out/report.html=id=\"figure-signals\""
           "out/report.html=id='f1-gpPt0'" "out/report.html=id='f2-gpPt0'"
           "out/report.html=trackline-manifest/1" "out/report.html=sensors.noise.seed")
trackline_cli_test(report_compare CODE 0 LOOSE_STDERR COPY ${W}/report_dir_compare/out ARGS report out
  ${needs_report_dirs} ${report_pages}
  STDOUT_HAS "(2 of 2 figures, the manifest)"
  EXISTS out/report.html ABSENT out/route.svg "out/.*"
  FILE_HAS "out/report.html=Compare: route-lawn-mower" "out/report.html=FDO-TLC"
           "out/report.html=rendered by trackline report from route.gp")
trackline_cli_test(report_sweep CODE 0 COPY ${W}/report_dir_sweep/out ARGS report out ${needs_report_dirs}
  ${report_pages}
  STDOUT_HAS "(1 of 1 figure, the manifest)"
  EXISTS out/report.html ABSENT "out/.*"
  FILE_HAS "out/report.html=Runs per controller" "out/report.html=q95" "out/report.html=The first 20 of 36 rows"
           "out/report.html=id=\"figure-itae\"")
# Without figures to inline or render: a note in the page and on stderr, still exit 0.
trackline_cli_test(report_run_mat CODE 0 COPY ${W}/report_dir_run_mat/out ARGS report out ${needs_report_dirs}
  STDOUT_HAS "(0 of 2 figures, the manifest)" STDERR_HAS "note: route: no figure" "--format mat"
  FILE_HAS "out/report.html=route: no figure" "out/report.html=Run: cli-short")
trackline_cli_test(report_compare_without_gnuplot CODE 0 PATH_ENV /nonexistent COPY ${W}/report_dir_compare/out
  ARGS report out ${needs_report_dirs}
  STDOUT_HAS "(0 of 2 figures, the manifest)" STDERR_HAS "gnuplot is not on PATH"
  FILE_HAS "out/report.html=gnuplot is not on PATH to render route.gp")
trackline_cli_test(report_compare_no_figures CODE 0 COPY ${W}/report_dir_compare/out
  ARGS report out --no-figures ${needs_report_dirs}
  STDOUT_HAS "(0 of 2 figures, the manifest)" FILE_HAS "out/report.html=--no-figures was given")
# The manifest.json that every command writes beside its outputs is shown in a <details>,
# pretty-printed, with the hashes of the files (test_html_report.cpp: one that is not JSON is
# shown as it is).
trackline_cli_test(report_manifest CODE 0 COPY ${W}/report_dir_run/out
  ARGS report out ${needs_report_dirs}
  STDOUT_HAS "the manifest"
  FILE_HAS "out/report.html=<details><summary>manifest.json</summary>" "out/report.html=trackline-manifest/1"
           "out/report.html=&quot;sha256&quot;")

# ---- bad input --------------------------------------------------------------------------
trackline_cli_test(report_missing_dir CODE 66 ARGS report nowhere
  STDERR_HAS "cannot read output directory 'nowhere': no such directory" ABSENT nowhere)
trackline_cli_test(report_dir_is_file CODE 66 PREPARE file:plain ARGS report plain STDERR_HAS "'plain': not a directory")
trackline_cli_test(report_not_output_dir CODE 66 PREPARE dir:empty ARGS report empty
  STDERR_HAS "empty is not a trackline output directory" "summary.json" "results.json" ABSENT empty/report.html)
trackline_cli_test(report_malformed_summary CODE 65 PREPARE file:bad/summary.json ARGS report bad
  STDERR_HAS "bad/summary.json:1:" "not valid JSON" ABSENT bad/report.html "bad/.*")
trackline_cli_test(help_report CODE 0 ARGS report --help
  STDOUT_HAS "Usage" "trackline report" "DIR" "--no-figures" "self-contained" "Exit codes")
trackline_cli_test(help_lists_report CODE 0 ARGS --help STDOUT_HAS "report")

# ---- the pages in a browser -------------------------------------------------------------
find_program(TRACKLINE_CHROMIUM NAMES chromium chromium-browser google-chrome)
find_program(TRACKLINE_PYTHON3 NAMES python3)
if(TRACKLINE_CHROMIUM)
  set(browser_python "")
  if(TRACKLINE_PYTHON3)
    set(browser_python -DPYTHON=${TRACKLINE_PYTHON3})
  endif()
  # trackline_browser_test(<name> <page> <min svg> [DOM_HAS a|b] [PASS_IF regex]): test cli.<name>.
  function(trackline_browser_test name page min_svg)
    cmake_parse_arguments(PARSE_ARGV 3 B "" "DOM_HAS;PASS_IF" "")
    set(defines -DCHROMIUM=${TRACKLINE_CHROMIUM} -DPAGE=${page} -DWORK=${W}/${name} -DMIN_SVG=${min_svg}
                ${browser_python})
    if(B_DOM_HAS)
      list(APPEND defines "-DDOM_HAS=${B_DOM_HAS}")
    endif()
    add_test(NAME cli.${name}
             COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/browser_check.cmake)
    set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 300 RESOURCE_LOCK chromium)
    if(B_PASS_IF)
      set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${B_PASS_IF}")
    else()
      set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED cli_report_pages)
    endif()
  endfunction()
  trackline_browser_test(browser_report_run ${W}/report_run/out/report.html 2
    DOM_HAS "Run: cli-short|figure-route|figure-signals|itae_we")
  trackline_browser_test(browser_report_compare ${W}/report_compare/out/report.html 2
    DOM_HAS "Compare: route-lawn-mower|FDO-TLC|figure-route|figure-signals")
  trackline_browser_test(browser_report_sweep ${W}/report_sweep/out/report.html 1
    DOM_HAS "figure-itae|Runs per controller|ndo-tlc")
  # The controls: each must fail the check, for its own reason.
  trackline_browser_test(browser_control_console ${F}/report_console_error.html 2
    PASS_IF "console messages: [^\n]*control: boom")
  if(TRACKLINE_PYTHON3)
    trackline_browser_test(browser_control_blank ${F}/report_blank.html 3
      PASS_IF "the screenshot is blank or malformed")
  endif()
else()
  message(STATUS "chromium not found: the browser tests of trackline report are skipped (apt-get install chromium)")
endif()
