# Renders an HTML page in headless Chromium and checks what a reader would see (report_tests.cmake):
#   cmake -DCHROMIUM=... -DPAGE=... -DWORK=... -DMIN_SVG=n [-DPYTHON=...] [-DDOM_HAS=a|b] -P browser_check.cmake
#
#   CHROMIUM  the browser
#   PAGE      the HTML file
#   WORK      scratch directory, emptied first: the browser's new profile and the screenshot
#   MIN_SVG   the page's DOM, as Chromium built it, must hold at least this many SVG figures:
#             <img> elements whose src is a data:image/svg+xml URI, as trackline report embeds
#             them (an SVG image runs no script and loads nothing)
#   DOM_HAS   substrings the DOM must contain ("|"-separated)
#   PYTHON    a Python 3 that checks the 1280 x 2000 screenshot is not blank
#             (png_not_blank.py); without it, only that the PNG exists and is larger than a
#             blank page's (about 13 kB)
# It fails if the browser logs a console message (an error of a script, or a blocked
# resource), if the DOM holds a <script>, a <link> or a URL the page would load (src= or
# href= to http(s)), or if the screenshot is blank.
cmake_minimum_required(VERSION 3.23)

set(failures "")
macro(fail message)
  string(APPEND failures "  - ${message}\n")
endmacro()

foreach(required CHROMIUM PAGE WORK MIN_SVG)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "browser_check.cmake: ${required} is not set")
  endif()
endforeach()
if(NOT EXISTS "${PAGE}")
  message(FATAL_ERROR "browser_check.cmake: ${PAGE} does not exist")
endif()

# The flags that work in a container as root; every run gets a new empty profile.
function(chromium out_var err_var)
  file(REMOVE_RECURSE "${WORK}/profile")
  file(MAKE_DIRECTORY "${WORK}/profile")
  execute_process(
    COMMAND "${CHROMIUM}" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run
            --disable-background-networking --disable-component-update --disable-sync
            --user-data-dir=${WORK}/profile --enable-logging=stderr --v=0 ${ARGN} "file://${PAGE}"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT code EQUAL 0)
    fail("chromium ${ARGN} exited with ${code}:\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# 1. The screenshot: the page as a reader sees it.
set(png "${WORK}/page.png")
chromium(shot_out shot_err --screenshot=${png} --window-size=1280,2000)
if(NOT EXISTS "${png}")
  fail("no screenshot ${png}")
else()
  file(SIZE "${png}" png_size)
  if(DEFINED PYTHON)
    execute_process(COMMAND "${PYTHON}" "${CMAKE_CURRENT_LIST_DIR}/png_not_blank.py" "${png}" 1280 2000 0.01
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message(STATUS "${out}${err}")
    if(NOT code EQUAL 0)
      fail("the screenshot is blank or malformed: ${out}${err}")
    endif()
  elseif(png_size LESS 30000)
    fail("the screenshot is ${png_size} bytes: a blank page's size")
  endif()
endif()

# 2. The DOM Chromium built: the figures are there and nothing is loaded from elsewhere.
chromium(dom dom_err --dump-dom)
string(REGEX MATCHALL "<img src=\"data:image/svg\\+xml;base64,[A-Za-z0-9+/=]+\"" svgs "${dom}")
list(LENGTH svgs svg_count)
message(STATUS "${svg_count} SVG images in the DOM of ${PAGE}")
if(svg_count LESS MIN_SVG)
  fail("${svg_count} SVG images (<img src=\"data:image/svg+xml;base64,...\">) in the DOM, expected at least ${MIN_SVG}")
endif()
foreach(forbidden "<script" "<link" "<iframe")
  string(FIND "${dom}" "${forbidden}" at)
  if(NOT at EQUAL -1)
    fail("the DOM holds ${forbidden}: the page must be self-contained")
  endif()
endforeach()
if(dom MATCHES "(src|href)=[\"']?https?:")
  fail("the DOM loads a resource from the network: ${CMAKE_MATCH_0}")
endif()
if(DEFINED DOM_HAS)
  string(REPLACE "|" ";" wanted "${DOM_HAS}")
  foreach(text IN LISTS wanted)
    string(FIND "${dom}" "${text}" at)
    if(at EQUAL -1)
      fail("the DOM lacks '${text}'")
    endif()
  endforeach()
endif()

# 3. The console: any message is a script error or a refused resource.
foreach(log IN ITEMS "${shot_err}" "${dom_err}")
  string(REGEX MATCHALL "[^\n]*:CONSOLE[^\n]*" console "${log}")
  if(console)
    fail("console messages: ${console}")
  endif()
endforeach()

if(failures)
  message(FATAL_ERROR "browser check of ${PAGE} failed:\n${failures}")
endif()
message(STATUS "browser check of ${PAGE} passed")
