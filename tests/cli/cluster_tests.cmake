# Sweeps beyond one process on existing engines (docs/sweep.md, "On a cluster"): the GNU
# parallel recipe run locally, 4 shards as jobs of `parallel -j2`, merged and compared with
# the unsharded sweep byte for byte (support/parallel_shards.sh). The Slurm recipe has its own
# target, `make test-slurm` (scripts/test-slurm.sh), since it starts daemons as root.

find_program(TRACKLINE_GNU_PARALLEL parallel)
find_program(TRACKLINE_BASH bash)
if(NOT TRACKLINE_GNU_PARALLEL OR NOT TRACKLINE_BASH)
  message(STATUS "GNU parallel (Debian package parallel) or bash not found: cli.sweep_gnu_parallel is skipped")
  add_test(NAME cli.sweep_gnu_parallel COMMAND ${CMAKE_COMMAND} -E echo "GNU parallel not found at configure time")
  set_tests_properties(cli.sweep_gnu_parallel PROPERTIES LABELS cli DISABLED TRUE)
else()
  add_test(NAME cli.sweep_gnu_parallel
    COMMAND ${TRACKLINE_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/parallel_shards.sh ${TRACKLINE_GNU_PARALLEL}
            $<TARGET_FILE:trackline_cli> ${TRACKLINE_CLI_FIXTURES}/sweep_mc.yaml 4 ${TRACKLINE_CLI_WORK}/sweep_gnu_parallel)
  set_tests_properties(cli.sweep_gnu_parallel PROPERTIES LABELS cli TIMEOUT 120
                       ENVIRONMENT TRACKLINE_CHECK_INVARIANTS=1)
endif()
