# End-to-end tests of `trackline report DIR` (docs/cli.md): a run, a compare, a sweep, a
# manoeuvre and an identify directory become one HTML page each, which headless Chromium then renders
# (cli/support/browser_check.cmake): a 1280 x 2000 screenshot that is not blank, the figures
# as SVG images in its DOM, nothing loaded from elsewhere and no console message. Two control
# pages show that the browser check fails when it should. Bad input: exit 66 or 65 naming the
# directory or file. A results directory is data, never code (docs/reliability.md, section
# 15): report runs no script of DIR (not with gnuplot on PATH), shows only the SVGs the
# manifest records with their SHA-256, reads only regular files (a FIFO does not hang it),
# and a crafted directory's SVG can run no script and load nothing in Chromium.

set(F ${TRACKLINE_CLI_FIXTURES})
set(W ${TRACKLINE_CLI_WORK})
set(report_dirs FIXTURES_SETUP cli_report_dirs)
set(needs_report_dirs FIXTURES_REQUIRED cli_report_dirs)

# ---- the directories to report on -------------------------------------------------------
trackline_cli_test(report_dir_run CODE 0 ARGS run ${F}/short.yaml --out out ${report_dirs}
  EXISTS out/route.svg out/signals.svg)
trackline_cli_test(report_dir_compare CODE 0
  ARGS compare ${PROJECT_SOURCE_DIR}/scenarios/route-lawn-mower.yaml --controllers tlc,fdo-tlc
       --set simulation.duration=30 --out out ${report_dirs}
  EXISTS out/route.svg out/signals.svg)
trackline_cli_test(report_dir_compare_scripts CODE 0
  ARGS compare ${PROJECT_SOURCE_DIR}/scenarios/route-lawn-mower.yaml --controllers tlc,fdo-tlc --no-figures
       --set simulation.duration=30 --out out ${report_dirs}
  EXISTS out/route.gp ABSENT out/route.svg)
trackline_cli_test(report_dir_sweep CODE 0 ARGS sweep ${F}/sweep_mc.yaml --jobs 2 --out out ${report_dirs}
  EXISTS out/itae.svg out/cases.csv)
trackline_cli_test(report_dir_run_mat CODE 0 ARGS run ${F}/short.yaml --format mat --out out ${report_dirs}
  ABSENT out/route.gp)
# Issue 25: the manoeuvre and identify directories (short trials on the paper's vessel).
trackline_cli_test(report_dir_manoeuvre CODE 0 ARGS manoeuvre zigzag ${F}/short.yaml --duration 60 --out out
  ${report_dirs} EXISTS out/zigzag.svg out/manoeuvre.json)
trackline_cli_test(report_dir_identify CODE 0 LOOSE_STDERR ARGS identify ${F}/short.yaml --duration 60 --set "disturbance.sine=[]" --out out
  ${report_dirs} EXISTS out/model.yaml out/identification.json)

# ---- the pages: each copies its directory, so the reports do not touch one another -------
set(report_pages FIXTURES_SETUP cli_report_pages)
trackline_cli_test(report_run CODE 0 COPY ${W}/report_dir_run/out ARGS report out ${needs_report_dirs}
  ${report_pages}
  STDOUT_HAS "wrote out/report.html (2 of 2 figures, the manifest)"
  EXISTS out/report.html ABSENT "out/.*"
  FILE_HAS "out/report.html=<!DOCTYPE html>" "out/report.html=Run: cli-short" "out/report.html=itae_we"
           "out/report.html=rad s^2" "out/report.html=id=\"figure-route\"" "out/report.html=id=\"figure-signals\""
           "out/report.html=<img src=" "out/report.html=data:image/svg+xml" "out/report.html=Content-Security-Policy"
           "out/report.html=trackline-manifest/1" "out/report.html=sensors.noise.seed"
           # Issue 25: the scenario in words and as a table, the status explained, the rest collapsed.
           "out/report.html=The paper&#39;s nonlinear first-order Nomoto model (vessel.type nomoto)"
           "out/report.html=FDO-TLC steers" "out/report.html=a yaw disturbance η(t) of 1 sine"
           "out/report.html=run 60 s at h = 0.01 s" "out/report.html=<td class=\"k\">vessel: nomoto</td>"
           "out/report.html=</b>: the run went to its end" "out/report.html=This run: max |y| over the last 10 %"
           "out/report.html=The scenario in full"
           "out/report.html=<details class=\"scenario\"><summary><code>vessel.mariner</code>")
trackline_cli_test(report_compare CODE 0 LOOSE_STDERR COPY ${W}/report_dir_compare/out ARGS report out
  ${needs_report_dirs} ${report_pages}
  STDOUT_HAS "(2 of 2 figures, the manifest)"
  EXISTS out/report.html ABSENT "out/.*"
  FILE_HAS "out/report.html=Compare: route-lawn-mower" "out/report.html=FDO-TLC")
trackline_cli_test(report_sweep CODE 0 COPY ${W}/report_dir_sweep/out ARGS report out ${needs_report_dirs}
  ${report_pages}
  STDOUT_HAS "(1 of 1 figure, the manifest)"
  EXISTS out/report.html ABSENT "out/.*"
  FILE_HAS "out/report.html=Runs per controller" "out/report.html=q95" "out/report.html=The first 20 of 36 rows"
           "out/report.html=id=\"figure-itae\"")
trackline_cli_test(report_manoeuvre CODE 0 COPY ${W}/report_dir_manoeuvre/out ARGS report out ${needs_report_dirs}
  ${report_pages}
  STDOUT_HAS "wrote out/report.html (1 of 1 figure, the manifest)"
  FILE_HAS "out/report.html=Manoeuvre: zigzag, cli-short" "out/report.html=first overshoot angle"
           "out/report.html=id=\"figure-zigzag\"" "out/report.html=The paper&#39;s nonlinear first-order Nomoto model"
           "out/report.html=<details class=\"scenario\"><summary><code>controller</code>")
trackline_cli_test(report_identify CODE 0 COPY ${W}/report_dir_identify/out ARGS report out ${needs_report_dirs}
  ${report_pages}
  STDOUT_HAS "wrote out/report.html (0 of 0 figures, the manifest)"
  FILE_HAS "out/report.html=Identify: cli-short" "out/report.html=The identified model"
           "out/report.html=standard error" "out/report.html=r_squared" "out/report.html=converged</b>:")
# Without figures to inline or render: a note in the page and on stderr, still exit 0.
trackline_cli_test(report_run_mat CODE 0 COPY ${W}/report_dir_run_mat/out ARGS report out ${needs_report_dirs}
  STDOUT_HAS "(0 of 2 figures, the manifest)" STDERR_HAS "note: route: no figure" "--format mat"
  FILE_HAS "out/report.html=route: no figure" "out/report.html=Run: cli-short")
# Issue 21 item 1: the scripts of a directory are never run, not even with gnuplot on PATH
# (here one that only leaves a mark): a .gp someone sent would run system() as the user.
trackline_cli_test(report_runs_no_script CODE 0 PATH_ENV ${F}/fake-gnuplot:/usr/bin:/bin
  COPY ${W}/report_dir_compare_scripts/out ARGS report out ${needs_report_dirs}
  STDOUT_HAS "(0 of 2 figures, the manifest)"
  STDERR_HAS "route.svg is missing" "trackline report does not run route.gp"
  FILE_HAS "out/report.html=does not run signals.gp" ABSENT GNUPLOT_RAN out/route.svg)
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

# ---- crafted directories: figures only as trackline wrote them, regular files only ------
# report_crafted_test(<name> FROM <dir> CODE <n> [STDOUT_HAS ...] [STDERR_HAS ...] [ABSENT ...]
#                     [FIFO rel...] [LINK rel=target...] [APPEND rel=text...] [WRITE rel=text...]
#                     [REMOVE rel...] [UPPER rel=word...]): copies <dir> to WORK/d, makes the
#                     changes (UPPER: each `word` upper-cased, the size kept), runs report d.
set(report_setup ${CMAKE_CURRENT_BINARY_DIR}/report_crafted_setup.cmake)
file(WRITE ${report_setup} [=[
cmake_parse_arguments(RC "" "FROM" "FIFO;LINK;APPEND;WRITE;REMOVE;UPPER" ${SETUP_ARGS})
file(COPY ${RC_FROM}/ DESTINATION ${WORK}/d)
foreach(rel IN LISTS RC_REMOVE)
  file(REMOVE ${WORK}/d/${rel})
endforeach()
foreach(item IN LISTS RC_APPEND)
  string(REGEX MATCH "^([^=]+)=(.*)$" matched "${item}")
  file(APPEND ${WORK}/d/${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
endforeach()
foreach(item IN LISTS RC_WRITE)
  string(REGEX MATCH "^([^=]+)=(.*)$" matched "${item}")
  string(REPLACE "\\q" "\"" text "${CMAKE_MATCH_2}")
  file(WRITE ${WORK}/d/${CMAKE_MATCH_1} "${text}")
endforeach()
foreach(item IN LISTS RC_UPPER)
  # The same size, another content: only the hash tells.
  string(REGEX MATCH "^([^=]+)=(.*)$" matched "${item}")
  set(rel ${CMAKE_MATCH_1})
  string(TOUPPER "${CMAKE_MATCH_2}" upper)
  file(READ ${WORK}/d/${rel} text)
  string(REPLACE "${CMAKE_MATCH_2}" "${upper}" text "${text}")
  file(WRITE ${WORK}/d/${rel} "${text}")
endforeach()
foreach(rel IN LISTS RC_FIFO)
  file(REMOVE ${WORK}/d/${rel})
  execute_process(COMMAND mkfifo ${WORK}/d/${rel} RESULT_VARIABLE made)
  if(NOT made EQUAL 0)
    message(FATAL_ERROR "mkfifo ${WORK}/d/${rel} failed")
  endif()
endforeach()
foreach(item IN LISTS RC_LINK)
  string(REGEX MATCH "^([^=]+)=(.*)$" matched "${item}")
  file(REMOVE ${WORK}/d/${CMAKE_MATCH_1})
  file(CREATE_LINK ${CMAKE_MATCH_2} ${WORK}/d/${CMAKE_MATCH_1} SYMBOLIC)
endforeach()
]=])
function(report_crafted_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "FROM;CODE" "STDOUT_HAS;STDERR_HAS;ABSENT;FILE_HAS;FIFO;LINK;APPEND;WRITE;REMOVE;UPPER")
  set(defines -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${W}/${name} -DCODE=${T_CODE} "-DARGS=report|d"
              -DSETUP_SCRIPT=${report_setup})
  foreach(key STDOUT_HAS STDERR_HAS ABSENT FILE_HAS)
    if(DEFINED T_${key})
      list(JOIN T_${key} "|" joined)
      list(APPEND defines "-D${key}=${joined}")
    endif()
  endforeach()
  set(setup FROM ${T_FROM})
  foreach(key FIFO LINK APPEND WRITE REMOVE UPPER)
    if(DEFINED T_${key})
      list(APPEND setup ${key} ${T_${key}})
    endif()
  endforeach()
  list(JOIN setup "|" joined)
  list(APPEND defines "-DSETUP_ARGS=${joined}")
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/expect.cmake)
  # A FIFO that hung the reader would end here, not in the test's own check.
  set_tests_properties(cli.${name} PROPERTIES LABELS cli FIXTURES_REQUIRED cli_report_dirs TIMEOUT 120)
endfunction()

# A figure is shown only as trackline wrote it: listed by a trackline manifest with its
# size and SHA-256 (a changed, unlisted or unvouched SVG gets a note in its place).
report_crafted_test(report_svg_changed FROM ${W}/report_dir_run/out CODE 0 APPEND "route.svg=<!-- x -->"
  STDOUT_HAS "(1 of 2 figures, the manifest)"
  STDERR_HAS "route.svg is not shown: its size or SHA-256 is not the one manifest.json records"
  FILE_HAS "d/report.html=id=\"figure-signals\"")
report_crafted_test(report_svg_same_size_changed FROM ${W}/report_dir_run/out CODE 0 UPPER route.svg=gnuplot
  STDOUT_HAS "(1 of 2 figures, the manifest)"
  STDERR_HAS "route.svg is not shown: its size or SHA-256 is not the one manifest.json records")
report_crafted_test(report_no_manifest FROM ${W}/report_dir_run/out CODE 0 REMOVE manifest.json
  STDOUT_HAS "(0 of 2 figures)" STDERR_HAS "route.svg is not shown: the directory has no manifest.json")
report_crafted_test(report_svg_foreign_manifest FROM ${W}/report_dir_run/out CODE 0
  WRITE "manifest.json={\\qformat\\q: \\qother-tool/1\\q, \\qfiles\\q: []}"
  STDOUT_HAS "(0 of 2 figures, the manifest)" STDERR_HAS "manifest.json is not a trackline manifest")
report_crafted_test(report_svg_unlisted FROM ${W}/report_dir_run/out CODE 0
  WRITE "manifest.json={\\qformat\\q: \\qtrackline-manifest/1\\q, \\qfiles\\q: []}"
  STDOUT_HAS "(0 of 2 figures, the manifest)" STDERR_HAS "manifest.json does not list it")
# Issue 21 item 2: only regular files are opened, without blocking: a FIFO (which no one
# writes) in place of any file report reads is refused with exit 66, and so is a symlink.
foreach(file manifest.json summary.json route.svg)
  report_crafted_test(report_fifo_${file} FROM ${W}/report_dir_run/out CODE 66 FIFO ${file}
    STDERR_HAS "'d/${file}': a FIFO, not a regular file" ABSENT d/report.html)
endforeach()
report_crafted_test(report_fifo_cases.csv FROM ${W}/report_dir_sweep/out CODE 66 FIFO cases.csv
  STDERR_HAS "cannot read sweep cases 'd/cases.csv': a FIFO, not a regular file" ABSENT d/report.html)
report_crafted_test(report_fifo_results.json FROM ${W}/report_dir_compare/out CODE 66 FIFO results.json
  STDERR_HAS "cannot read compare results 'd/results.json': a FIFO, not a regular file" ABSENT d/report.html)
report_crafted_test(report_link_svg FROM ${W}/report_dir_run/out CODE 66 LINK route.svg=signals.svg
  STDERR_HAS "cannot read figure 'd/route.svg': a symbolic link, not a regular file" ABSENT d/report.html)

# A manifest whose scenario this build cannot read: a note, and the rest of the page.
report_crafted_test(report_unreadable_scenario FROM ${W}/report_dir_run/out CODE 0
  WRITE "manifest.json={\\qformat\\q: \\qtrackline-manifest/1\\q, \\qfiles\\q: [], \\qscenario\\q: \\qvessel: {type: boat}\\q}"
  STDOUT_HAS "(0 of 2 figures, the manifest)"
  FILE_HAS "d/report.html=<b>No scenario.</b> manifest.json&#39;s scenario could not be read" "d/report.html=itae_we")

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
  trackline_browser_test(browser_report_manoeuvre ${W}/report_manoeuvre/out/report.html 1
    DOM_HAS "figure-zigzag|first overshoot angle|The scenario in full")
  trackline_browser_test(browser_report_identify ${W}/report_identify/out/report.html 0
    DOM_HAS "The identified model|standard error")
  # Issue 21 item 1: a crafted directory (an SVG with <script>, on* handlers, javascript:
  # links, <foreignObject> and remote images, style sheets and scripts; a .gp that calls
  # system(); a <script> in the scenario name) runs no script, loads nothing from a local
  # listener and runs no .gp (report_payload_check.py).
  if(TRACKLINE_PYTHON3)
    add_test(NAME cli.browser_report_crafted_directory
             COMMAND ${TRACKLINE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/report_payload_check.py
                     $<TARGET_FILE:trackline_cli> ${TRACKLINE_CHROMIUM} ${W}/report_dir_run/out
                     ${W}/browser_report_crafted_directory)
    set_tests_properties(cli.browser_report_crafted_directory PROPERTIES LABELS cli TIMEOUT 300
                         RESOURCE_LOCK chromium FIXTURES_REQUIRED cli_report_dirs)
  endif()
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
