# The memory bounds of issue 21 item 3 (docs/reliability.md section 17): runs trackline under
# trackline_peak_rss and checks its exit code, its peak RSS and what it wrote. A memory and
# size check, not a timing.
#   cmake -DEXE=trackline -DRSS=trackline_peak_rss -DWORK=dir -DFIXTURES=dir
#         -DKIND=compare_rows|route_30000|mat_too_large -P bounded_memory.cmake
cmake_minimum_required(VERSION 3.23)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# Runs trackline ARGS under a peak-RSS limit of LIMIT_MB; requires exit CODE.
function(run_bounded limit_mb code)
  execute_process(COMMAND ${RSS} ${limit_mb} ${EXE} ${ARGN} WORKING_DIRECTORY ${WORK}
                  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${KIND}: exit ${result}\n${err}")
  if(result EQUAL 99)
    file(REMOVE_RECURSE ${WORK})
    message(FATAL_ERROR "${KIND}: the peak RSS exceeded ${limit_mb} MB")
  endif()
  if(NOT result EQUAL code)
    file(REMOVE_RECURSE ${WORK})
    message(FATAL_ERROR "${KIND}: exit ${result}, expected ${code}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

if(KIND STREQUAL "compare_rows")
  # 1e5 rows x 5 controllers: the CSVs (31 MB each) and the samples were all held, ~280 MB;
  # streamed, the peak is that of one run's buffers.
  set(args ${FIXTURES}/short.yaml --set simulation.duration=1000 --set output.interval=0.01 --no-figures)
  run_bounded(100 0 compare ${args} --out cmp)
  # What is streamed is what was built whole: the same bytes as run's trajectory.csv.
  run_bounded(100 0 run ${args} --set controller.type=ndo-tlc --out one)
  file(SHA256 ${WORK}/cmp/ndo-tlc.csv streamed)
  file(SHA256 ${WORK}/one/trajectory.csv single)
  file(SIZE ${WORK}/cmp/ndo-tlc.csv bytes)
  if(NOT streamed STREQUAL single OR bytes LESS 20000000)
    file(REMOVE_RECURSE ${WORK})
    message(FATAL_ERROR "compare_rows: ndo-tlc.csv (${bytes} bytes) differs from run's trajectory.csv")
  endif()
elseif(KIND STREQUAL "route_30000")
  # 30,000 waypoints zig-zagging 200 m apart with a switch radius: its 29,998 switch circles
  # of 181 points made route.gp 198 MB. The run is 10 s long.
  set(points "[0, 0]")
  foreach(i RANGE 1 29999)
    math(EXPR x "${i} * 200")
    math(EXPR y "(${i} % 2) * 200")
    string(APPEND points ", [${x}, ${y}]")
  endforeach()
  file(WRITE ${WORK}/route.yaml
       "name: many-waypoints\npath:\n  type: waypoints\n  switch_radius: 50\n  points: [${points}]\n"
       "simulation: {duration: 10, step: 0.01}\n")
  file(SIZE ${WORK}/route.yaml input_bytes)
  run_bounded(150 0 run route.yaml --out out --no-figures)
  file(SIZE ${WORK}/out/route.gp script_bytes)
  file(STRINGS ${WORK}/out/route.gp note REGEX "switch circles not drawn: more than 200")
  file(REMOVE_RECURSE ${WORK})
  message(STATUS "route_30000: route.yaml ${input_bytes} bytes, route.gp ${script_bytes} bytes")
  if(script_bytes GREATER 5000000)
    message(FATAL_ERROR "route_30000: route.gp is ${script_bytes} bytes, above 5 MB")
  endif()
  if(NOT note)
    message(FATAL_ERROR "route_30000: route.gp does not say that the switch circles were not drawn")
  endif()
elseif(KIND STREQUAL "mat_too_large")
  # 1e11 rows held for the MAT file: a reservation no machine grants. It was "out of memory",
  # exit 70 (a bug); now the trajectory's size, exit 65, and nothing written.
  run_bounded(200 65 run ${FIXTURES}/short.yaml --set simulation.duration=1e9 --set output.interval=0 --format mat
              --allow-long --out out)
  if(NOT err MATCHES "simulation.duration: the trajectory's 100000000002 rows \\([0-9.e+]+ GB\\) do not fit in memory")
    message(FATAL_ERROR "mat_too_large: stderr does not name the trajectory's size")
  endif()
  if(EXISTS ${WORK}/out/trajectory.mat OR EXISTS ${WORK}/out/summary.json)
    message(FATAL_ERROR "mat_too_large: an output was written")
  endif()
else()
  message(FATAL_ERROR "bounded_memory.cmake: unknown KIND ${KIND}")
endif()
file(REMOVE_RECURSE ${WORK})
