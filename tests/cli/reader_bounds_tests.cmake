# Every reader is bounded and reads one dialect (docs/reliability.md, section 11; docs/cli.md,
# "Limits of the input files"): deep nesting, a device in place of a file, counts that would
# size an allocation, duplicate JSON keys, YAML tags, anchors, merge keys and a second
# document in a --set value are refused with exit 65 and a message naming file and key, by
# every reader alike; and the largest inputs the limits admit stay under the stated memory
# bound (reader_memory.cmake, under trackline_peak_rss).

set(R ${TRACKLINE_CLI_WORK})
set(S ${CMAKE_CURRENT_SOURCE_DIR}/cli/support)
set(F ${TRACKLINE_CLI_FIXTURES})

# reader_bounds_test(<name> CODE <n> ARGS ... STDERR_HAS ... [ABSENT ...] SETUP_ARGS ...): a
# CLI test (expect.cmake) whose inputs the setup script below writes first.
function(reader_bounds_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "CODE" "ARGS;STDERR_HAS;ABSENT;SETUP_ARGS")
  set(defines -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${TRACKLINE_CLI_WORK}/${name} -DCODE=${T_CODE}
              -DSETUP_SCRIPT=${reader_setup})
  foreach(key ARGS STDERR_HAS ABSENT SETUP_ARGS)
    if(DEFINED T_${key})
      list(JOIN T_${key} "|" joined)
      list(APPEND defines "-D${key}=${joined}")
    endif()
  endforeach()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# A setup script for expect.cmake's SETUP_SCRIPT: writes FILE with CONTENT (escapes \n) or
# links it to /dev/zero (CONTENT "@ZERO@"), or nests DEPTH brackets.
set(reader_setup ${CMAKE_CURRENT_BINARY_DIR}/reader_bounds_setup.cmake)
file(WRITE ${reader_setup} [=[
cmake_parse_arguments(RB "" "FILE;CONTENT;DEPTH;ROWS;FILE2;CONTENT2" "" ${SETUP_ARGS})
if(NOT RB_FILE)
  return()  # a test of arguments only
endif()
# Paths are relative to WORK, where the command runs.
set(RB_FILE ${WORK}/${RB_FILE})
get_filename_component(dir ${RB_FILE} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
if(RB_CONTENT STREQUAL "@ZERO@")
  file(CREATE_LINK /dev/zero ${RB_FILE} SYMBOLIC)
elseif(RB_DEPTH)
  string(REPEAT "[" ${RB_DEPTH} open)
  string(REPEAT "]" ${RB_DEPTH} close)
  file(WRITE ${RB_FILE} "${open}${close}")
else()
  string(REPLACE "\\n" "\n" text "${RB_CONTENT}")
  string(REPLACE "\\q" "\"" text "${text}")
  file(WRITE ${RB_FILE} "${text}")
endif()
if(RB_FILE2)
  set(RB_FILE2 ${WORK}/${RB_FILE2})
  string(REPLACE "\\n" "\n" text "${RB_CONTENT2}")
  string(REPLACE "\\q" "\"" text "${text}")
  file(WRITE ${RB_FILE2} "${text}")
endif()
if(RB_ROWS)
  file(WRITE ${dir}/rows.json "{\"format\": \"trackline-sweep-rows/1\", \"spec_hash\": \"0\", \"rows\": []}")
endif()
]=])

# ---- merge inputs: nesting, a device, huge counts, duplicate keys ---------------------------
reader_bounds_test(reader_merge_deep_nesting CODE 65 ARGS merge d --out out
  SETUP_ARGS FILE d/shard.json DEPTH 50000 ROWS 1
  STDERR_HAS "d/shard.json:1:17: nested deeper than 16 levels" ABSENT out)
reader_bounds_test(reader_merge_rows_deep_nesting CODE 65 ARGS merge d --out out
  SETUP_ARGS FILE d/rows.json DEPTH 50000
             FILE2 d/shard.json CONTENT2 "{\\qformat\\q: \\qtrackline-sweep-shard/1\\q, \\qspec_hash\\q: \\q0\\q, \\qtrackline_version\\q: \\q0\\q, \\qcases\\q: 1, \\qcontrollers\\q: [\\qtlc\\q], \\qparameters\\q: [], \\qshard\\q: 0, \\qshards\\q: 1, \\qrows\\q: 1}"
  STDERR_HAS "d/rows.json:1:17: nested deeper than 16 levels" ABSENT out)
reader_bounds_test(reader_merge_dev_zero CODE 65 ARGS merge d --out out
  SETUP_ARGS FILE d/shard.json CONTENT @ZERO@ ROWS 1
  STDERR_HAS "d/shard.json: file is more than 2097152 bytes; shard.json files are limited to 2097152 bytes"
  ABSENT out)
reader_bounds_test(reader_merge_huge_cases CODE 65 ARGS merge d --out out
  SETUP_ARGS FILE d/shard.json ROWS 1 CONTENT "{\\qformat\\q: \\qtrackline-sweep-shard/1\\q, \\qspec_hash\\q: \\q0\\q, \\qtrackline_version\\q: \\q0\\q, \\qcases\\q: 1e18, \\qcontrollers\\q: [\\qtlc\\q], \\qparameters\\q: [], \\qshard\\q: 0, \\qshards\\q: 1, \\qrows\\q: 0}"
  STDERR_HAS "d/shard.json: cases: expected a whole number from 0 to 500000, got 1e+18" ABSENT out)
# Finding F3: a number beyond a double was nlohmann's out_of_range, exit 70.
reader_bounds_test(reader_merge_number_beyond_double CODE 65 ARGS merge d --out out
  SETUP_ARGS FILE d/shard.json ROWS 1 CONTENT "{\\qformat\\q: \\qtrackline-sweep-shard/1\\q,\\n \\qshards\\q: 1e400}"
  STDERR_HAS "d/shard.json:2:12: not valid JSON: the number 1e400 is out of range for a double" ABSENT out)
# The largest `cases` admitted with no rows: refused from the rows, nothing sized by `cases`.
reader_bounds_test(reader_merge_max_cases_no_rows CODE 65 ARGS merge d --out out
  SETUP_ARGS FILE d/shard.json ROWS 1 CONTENT "{\\qformat\\q: \\qtrackline-sweep-shard/1\\q, \\qspec_hash\\q: \\q0\\q, \\qtrackline_version\\q: \\q0\\q, \\qcases\\q: 500000, \\qcontrollers\\q: [\\qtlc\\q], \\qparameters\\q: [], \\qshard\\q: 0, \\qshards\\q: 1, \\qrows\\q: 0}"
  STDERR_HAS "merge: d lacks case 0 with tlc" ABSENT out)
reader_bounds_test(reader_merge_duplicate_key CODE 65 ARGS merge d --out out
  SETUP_ARGS FILE d/shard.json ROWS 1 CONTENT "{\\qformat\\q: \\qtrackline-sweep-shard/1\\q,\\n \\qformat\\q: \\qx\\q}"
  STDERR_HAS "d/shard.json:2:2: format: duplicate key (first given at line 1, column 2)" ABSENT out)

# ---- manifests given to --from ---------------------------------------------------------------
reader_bounds_test(reader_manifest_dev_zero CODE 65 ARGS run --from m.json --out out
  SETUP_ARGS FILE m.json CONTENT @ZERO@
  STDERR_HAS "m.json: file is more than 8388608 bytes; manifest files are limited to 8388608 bytes" ABSENT out)
reader_bounds_test(reader_manifest_deep_nesting CODE 65 ARGS sweep --from m.json --out out
  SETUP_ARGS FILE m.json DEPTH 50000
  STDERR_HAS "m.json:1:17: nested deeper than 16 levels" ABSENT out)
reader_bounds_test(reader_manifest_duplicate_key CODE 65 ARGS run --from m.json --out out
  SETUP_ARGS FILE m.json CONTENT "{\\qformat\\q: \\qtrackline-manifest/1\\q, \\qcommand\\q: \\qrun\\q, \\qcommand\\q: \\qsweep\\q}"
  STDERR_HAS "m.json:1:54: command: duplicate key (first given at line 1, column 36)" ABSENT out)

# ---- report's JSON -----------------------------------------------------------------------------
reader_bounds_test(reader_report_duplicate_key CODE 65 ARGS report d
  SETUP_ARGS FILE d/summary.json CONTENT "{\\qa\\q: 1, \\qa\\q: 2}"
  STDERR_HAS "d/summary.json:1:10: a: duplicate key (first given at line 1, column 2)" ABSENT d/report.html)
# report reads only regular files of DIR, not through a link (issue 21): refused before a byte.
reader_bounds_test(reader_report_dev_zero CODE 66 ARGS report d
  SETUP_ARGS FILE d/summary.json CONTENT @ZERO@
  STDERR_HAS "cannot read summary 'd/summary.json': a symbolic link, not a regular file" ABSENT d/report.html)

# ---- one YAML dialect: the same refusal in the scenario, --set, the spec and its base ---------
reader_bounds_test(reader_yaml_tag_scenario CODE 65 ARGS check s.yaml
  SETUP_ARGS FILE s.yaml CONTENT "vessel: {K: !!int 0.707}\\n"
  STDERR_HAS "s.yaml:1:13: tags (!!int) are not supported")
reader_bounds_test(reader_yaml_tag_set CODE 65 ARGS check ${F}/short.yaml --set "vessel.K=!!binary AAAA"
  STDERR_HAS "vessel.K: tags (!!binary) are not supported")
reader_bounds_test(reader_yaml_custom_tag_spec CODE 65 ARGS sweep spec.yaml --out out
  SETUP_ARGS FILE spec.yaml CONTENT "base: ${F}/short.yaml\\ngrid:\\n  vessel.K: !foo [0.5]\\n"
  STDERR_HAS "spec.yaml:3:13: tags (!foo) are not supported" ABSENT out)
reader_bounds_test(reader_yaml_merge_key_scenario CODE 65 ARGS check s.yaml
  SETUP_ARGS FILE s.yaml CONTENT "vessel: {<<: {K: 0.7}}\\n"
  STDERR_HAS "s.yaml:1:10: merge keys (<<) are not supported")
reader_bounds_test(reader_yaml_merge_key_spec CODE 65 ARGS sweep spec.yaml --out out
  SETUP_ARGS FILE spec.yaml CONTENT "base: ${F}/short.yaml\\nset: {<<: {vessel.K: 0.7}}\\ngrid: {vessel.T: [0.3]}\\n"
  STDERR_HAS "spec.yaml:2:7: merge keys (<<) are not supported" ABSENT out)
reader_bounds_test(reader_yaml_alias_base CODE 65 ARGS sweep spec.yaml --out out
  SETUP_ARGS FILE spec.yaml CONTENT "base: b.yaml\\ngrid: {vessel.T: [0.3]}\\n"
             FILE2 b.yaml CONTENT2 "vessel: &v {K: 0.7}\\n"
  STDERR_HAS "b.yaml:1:9: anchors and aliases (&name, *name) are not supported" ABSENT out)
reader_bounds_test(reader_yaml_set_second_document CODE 65 ARGS check ${F}/short.yaml --set "vessel.K=1\n---\nb: 2"
  STDERR_HAS "vessel.K: the value is not valid YAML: more than one YAML document")

# ---- the memory bound: the largest admissible inputs under 200 MB peak RSS ------------------
# Not under a sanitizer: ASan's shadow memory and quarantine are not the program's memory.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
foreach(kind spec spec_zeros scenario scenario_zeros manifest shard)
  set(code 65)
  if(kind STREQUAL "spec" OR kind STREQUAL "scenario")
    set(code 0)
  endif()
  add_test(NAME cli.reader_memory_${kind}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackline_cli> -DRSS=$<TARGET_FILE:trackline_peak_rss>
                   -DWORK=${R}/reader_memory_${kind} -DKIND=${kind} -DSOURCE=${PROJECT_SOURCE_DIR} -DCODE=${code}
                   -DLIMIT_MB=200 -P ${S}/reader_memory.cmake)
  set_tests_properties(cli.reader_memory_${kind} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
endif()
