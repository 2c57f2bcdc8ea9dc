# Provenance (docs/cli.md, "Provenance"): every output directory gets manifest.json, its
# hashes are those of the files, and `--from DIR/manifest.json` reproduces the outputs byte
# for byte (check_manifest.cmake compares the two manifests' file lists and hashes, which it
# has checked against the files). Each replay writes to the same relative --out as the
# original, in its own directory: the gnuplot scripts name the directory they were written to.

set(P ${TRACKLINE_CLI_WORK})
set(F ${TRACKLINE_CLI_FIXTURES})

# trackline_manifest_check(<name> DIR <dir> [REPLAY <dir>] COMMAND <command> REQUIRES <fixture>)
function(trackline_manifest_check name)
  cmake_parse_arguments(PARSE_ARGV 1 M "" "DIR;REPLAY;COMMAND;REQUIRES" "")
  set(defines -DDIR=${M_DIR} -DCOMMAND=${M_COMMAND})
  if(M_REPLAY)
    list(APPEND defines -DREPLAY=${M_REPLAY})
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/check_manifest.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli FIXTURES_REQUIRED "${M_REQUIRES}")
endfunction()

# ---- run: with an override and a seeded sea, figures and all ---------------------------------
trackline_cli_test(provenance_run CODE 0
  ARGS run ${F}/short.yaml --set controller.type=ndo-tlc --set sensors.noise.heading=0.002
       --set sensors.noise.seed=11 --out run
  EXISTS run/manifest.json
  JSON run/manifest.json JSON_KEYS format trackline command command_line working_directory inputs overrides scenario
       seeds options started finished files
  JSON_EQ command=run
  FILE_HAS "run/manifest.json=\"sensors.noise.seed\": 11" "run/manifest.json=controller.type=ndo-tlc"
       "run/manifest.json=\"sha256\":"
  FIXTURES_SETUP provenance_run)
trackline_cli_test(provenance_run_replay CODE 0
  ARGS run --from ${P}/provenance_run/run/manifest.json --out run
  SAME "run/trajectory.csv=${P}/provenance_run/run/trajectory.csv"
       "run/summary.json=${P}/provenance_run/run/summary.json"
  FILE_HAS "run/manifest.json=\"replayed_inputs\":"
  FIXTURES_REQUIRED provenance_run FIXTURES_SETUP provenance_run_replay)
trackline_manifest_check(provenance_run_manifest DIR ${P}/provenance_run/run
  REPLAY ${P}/provenance_run_replay/run COMMAND run REQUIRES "provenance_run;provenance_run_replay")

# ---- compare ----------------------------------------------------------------------------------
trackline_cli_test(provenance_compare CODE 0
  ARGS compare ${F}/short.yaml --controllers fdo-tlc,los-pid --no-figures --out run
  JSON run/manifest.json JSON_EQ command=compare
  FILE_HAS "run/manifest.json=\"controllers\": \"fdo-tlc,los-pid\""
  FIXTURES_SETUP provenance_compare)
trackline_cli_test(provenance_compare_replay CODE 0
  ARGS compare --from ${P}/provenance_compare/run/manifest.json --jobs 1 --out run
  SAME "run/results.json=${P}/provenance_compare/run/results.json"
       "run/fdo-tlc.csv=${P}/provenance_compare/run/fdo-tlc.csv"
  FIXTURES_REQUIRED provenance_compare FIXTURES_SETUP provenance_compare_replay)
trackline_manifest_check(provenance_compare_manifest DIR ${P}/provenance_compare/run
  REPLAY ${P}/provenance_compare_replay/run COMMAND compare REQUIRES "provenance_compare;provenance_compare_replay")

# ---- sweep (Monte Carlo, a shard), replayed and merged ------------------------------------------
trackline_cli_test(provenance_sweep CODE 0
  ARGS sweep sweep_mc.yaml --shard 1/2 --jobs 2 --no-figures --out run
  COPY ${F}/sweep_mc.yaml ${F}/sweep_base.yaml
  JSON run/manifest.json JSON_EQ command=sweep
  FILE_HAS "run/manifest.json=\"monte_carlo.seed\": 7" "run/manifest.json=\"shard\": \"1/2\""
  FIXTURES_SETUP provenance_sweep)
trackline_cli_test(provenance_sweep_replay CODE 0
  ARGS sweep --from ${P}/provenance_sweep/run/manifest.json --jobs 1 --out run
  SAME "run/cases.csv=${P}/provenance_sweep/run/cases.csv"
       "run/summary.json=${P}/provenance_sweep/run/summary.json"
       "run/rows.json=${P}/provenance_sweep/run/rows.json"
  FIXTURES_REQUIRED provenance_sweep FIXTURES_SETUP provenance_sweep_replay)
trackline_manifest_check(provenance_sweep_manifest DIR ${P}/provenance_sweep/run
  REPLAY ${P}/provenance_sweep_replay/run COMMAND sweep REQUIRES "provenance_sweep;provenance_sweep_replay")

# The replay reads no file but the manifest: the spec and base scenario texts are in it (the
# relative paths it recorded name nothing in this test's directory).
trackline_cli_test(provenance_sweep_replay_alone CODE 0
  ARGS sweep --from manifest.json --out run
  COPY ${P}/provenance_sweep/run/manifest.json
  SAME "run/cases.csv=${P}/provenance_sweep/run/cases.csv"
  FIXTURES_REQUIRED provenance_sweep)

trackline_cli_test(provenance_merge CODE 0
  ARGS merge ${P}/provenance_sweep/run ${P}/provenance_sweep_shard0/run --no-figures --out merged
  JSON merged/manifest.json JSON_EQ command=merge
  FILE_HAS "merged/manifest.json=\"shards\":"
  FIXTURES_REQUIRED "provenance_sweep;provenance_sweep_shard0" FIXTURES_SETUP provenance_merge)
trackline_cli_test(provenance_sweep_shard0 CODE 0
  ARGS sweep ${F}/sweep_mc.yaml --shard 0/2 --no-figures --out run
  FIXTURES_SETUP provenance_sweep_shard0)
trackline_manifest_check(provenance_merge_manifest DIR ${P}/provenance_merge/merged COMMAND merge
  REQUIRES provenance_merge)

# ---- every other command that writes a directory --------------------------------------------
trackline_cli_test(provenance_manoeuvre CODE 0
  ARGS manoeuvre turning-circle ${F}/short.yaml --duration 60 --no-figures --out trial
  FIXTURES_SETUP provenance_manoeuvre)
trackline_manifest_check(provenance_manoeuvre_manifest DIR ${P}/provenance_manoeuvre/trial COMMAND manoeuvre
  REQUIRES provenance_manoeuvre)

# ---- bad --from: a clear message and the documented exit code, nothing written -----------------
trackline_cli_test(from_missing CODE 66 ARGS run --from no_such/manifest.json --out out
  STDERR_HAS "cannot read manifest" "no_such/manifest.json" ABSENT out)
trackline_cli_test(from_not_json CODE 65 ARGS run --from bad.json --out out
  PREPARE file:bad.json STDERR_HAS "bad.json" "not a trackline manifest" ABSENT out)
trackline_cli_test(from_other_command CODE 65
  ARGS sweep --from ${P}/provenance_run/run/manifest.json --out out
  STDERR_HAS "command" "the manifest of a 'run'" "trackline run --from" ABSENT out
  FIXTURES_REQUIRED provenance_run)
trackline_cli_test(from_with_scenario CODE 64 ARGS run ${F}/short.yaml --from manifest.json --out out
  STDERR_HAS "--from" ABSENT out)
trackline_cli_test(from_with_set CODE 64 ARGS run --from manifest.json --set vessel.T=1 --out out
  STDERR_HAS "--from" ABSENT out)
trackline_cli_test(sweep_needs_spec CODE 64 ARGS sweep --out out STDERR_HAS "SPEC or --from" ABSENT out)
