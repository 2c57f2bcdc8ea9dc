find_package(benchmark REQUIRED)
# The route benchmarks read scenarios/route-lawn-mower.yaml through the scenario library, which
# is built with the CLI.
if(NOT TARGET trackline_scenario)
  message(FATAL_ERROR "TRACKLINE_BUILD_BENCH needs TRACKLINE_BUILD_APP=ON (the route benchmarks read a scenario file)")
endif()
add_executable(trackline_bench bench_controllers.cpp)
target_link_libraries(trackline_bench PRIVATE trackline trackline_scenario benchmark::benchmark trackline_warnings)
target_compile_definitions(trackline_bench PRIVATE TRACKLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The benchmark builds its paper plant as the unit tests do (tests/support/line_plant.hpp).
target_include_directories(trackline_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The batch engine's throughput (issue 26 requirement 3, docs/performance.md "The batch engine").
add_executable(trackline_batch_sweep batch_sweep.cpp)
target_link_libraries(trackline_batch_sweep PRIVATE trackline trackline_warnings)
add_executable(trackline_run_steps run_steps.cpp)
target_link_libraries(trackline_run_steps PRIVATE trackline trackline_warnings)
# The hand-written floor of paper case 3's step (issue 26 requirement 4, bench/floor-ratio.sh):
# no trackline code, trackline's floating-point flags (trackline_options).
add_executable(trackline_floor_case3 floor_case3.cpp)
target_link_libraries(trackline_floor_case3 PRIVATE trackline trackline_warnings)
