# Injection, arithmetic and key paths (docs/reliability.md, section 13): user text reaches no
# interpreter and no terminal raw, shard and size limits that cannot wrap, one spelling per
# key. The property tests of the escapes are tests/io/test_injection.cpp, the limits and key
# paths tests/io/test_sweep_limits.cpp.

# A newline and a gnuplot command in --out: written only as escaped strings, never run
# (with gnuplot on PATH the figures are rendered, which is when the command used to run).
add_test(NAME cli.inject_out_newline
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${TRACKLINE_CLI_WORK}/inject_out_newline
          -DSCENARIO=${F}/sweep_base.yaml -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/inject_out.cmake)
set_tests_properties(cli.inject_out_newline PROPERTIES LABELS cli)

# A scenario name with terminal control characters: stdout shows it escaped, as JSON does,
# and check's YAML escapes it too. (No '[' in it: CMake's lists would swallow what follows.)
trackline_cli_test(inject_scenario_name CODE 0 ARGS run ${F}/control_name.yaml --out out --no-figures
  STDOUT_HAS "ship\\x07\\x1b\\x7f\\u009b\\nsecond line"
  FILE_HAS "out/summary.json=ship\\u0007\\u001b")
trackline_cli_test(inject_scenario_name_check CODE 0 ARGS check ${F}/control_name.yaml
  STDOUT_HAS "name: \"ship\\x07\\x1B\\x7F\\x9B\\nsecond line\"")

# --shard N beyond the limit (it used to run the cases in reverse and exit 0).
trackline_cli_test(inject_shard_wraps CODE 64 ARGS sweep ${F}/sweep_grid.yaml --shard 2/18446744073709551615 --out out
  STDERR_HAS "'2/18446744073709551615' is not K/N with whole numbers 0 <= K < N <= 500000" ABSENT out)

# A 10^9-case grid: refused before any run (it used to run out of memory after 15 s).
trackline_cli_test(inject_huge_grid CODE 65 ARGS sweep ${F}/sweep_huge_grid.yaml --out out
  STDERR_HAS "sweep_huge_grid.yaml:7:3: grid.vessel.K: the grid has more than 500000 cases" ABSENT out)

# One key in two spellings, and a nested set against a dotted grid key.
trackline_cli_test(inject_two_spellings CODE 65 ARGS sweep ${F}/sweep_two_spellings.yaml --out out
  STDERR_HAS "sweep_two_spellings.yaml:7:3: grid.disturbance.sine[0].amplitude: 'disturbance.sine[0].amplitude' and grid.disturbance.sine[00].amplitude (line 6) are two spellings of one key"
  ABSENT out)
trackline_cli_test(inject_set_overlap CODE 65 ARGS sweep ${F}/sweep_set_overlap.yaml --out out
  STDERR_HAS "sweep_set_overlap.yaml:8:3: grid.controller.k: is also given in set (line 5)" ABSENT out)

# What a row costs in memory, the figure behind the size limits (two sweeps, ~20 s).
# Not under a sanitizer: ASan's shadow memory and quarantine are not the program's memory.
if(TRACKLINE_GNU_TIME AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  add_test(NAME cli.inject_sweep_row_memory
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackline_cli> -DTIME=${TRACKLINE_GNU_TIME}
            -DBASE=${F}/sweep_base.yaml -DWORK=${TRACKLINE_CLI_WORK}/inject_sweep_row_memory
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/sweep_row_memory.cmake)
  set_tests_properties(cli.inject_sweep_row_memory PROPERTIES LABELS "cli;long" TIMEOUT 300)
endif()
