# The hand-written floor of paper case 3's step (bench/floor_case3.cpp, issue 26 requirement 4)
# computes what `trackline run` computes: ITAE w_e, IAE y and ITAE y equal to 1e-14 relative,
# for TLC and FDO-TLC, over 40 s of simulated time at h = 0.001 s (40 000 steps, well under a
# second each). bench/floor-ratio.sh times the two against each other; this test keeps the
# floor honest when the library's arithmetic changes. The bench build defines the target
# (bench/CMakeLists.txt); a build without it builds the floor here.
if(NOT TARGET trackline_floor_case3 AND NOT TRACKLINE_BUILD_BENCH)
  add_executable(trackline_floor_case3 ${PROJECT_SOURCE_DIR}/bench/floor_case3.cpp)
  target_link_libraries(trackline_floor_case3 PRIVATE trackline trackline_warnings)
endif()
foreach(controller tlc fdo-tlc)
  add_test(NAME cli.floor_agrees.${controller}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/floor_agrees.py $<TARGET_FILE:trackline_cli>
                   $<TARGET_FILE:trackline_floor_case3> ${PROJECT_SOURCE_DIR}/scenarios/paper-case3.yaml ${controller}
                   0.001 40 ${TRACKLINE_CLI_WORK}/floor_agrees)
  set_tests_properties(cli.floor_agrees.${controller} PROPERTIES LABELS cli)
endforeach()
