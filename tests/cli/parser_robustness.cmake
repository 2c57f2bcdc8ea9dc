# Scenario parser robustness (issue 4, item 5): every bad input gives its exact exit code and
# exactly the expected stderr, one line "file:line:col: key.path: problem" (docs/scenario-
# format.md, "Errors and limits"). Odd and large inputs are generated at test time by
# cli/fixtures/parser/generate.cmake; nothing large or binary is committed.
# Run them alone with: ctest --test-dir build -R cli.parser_

set(TRACKLINE_PARSER_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures/parser)

# trackline_parser_test(<name> CODE <exit code> ARGS <arg>... [COPY <fixture>...]
#   [GENERATE <file>=<kind>:<argument>...] [STDERR_LINES <line>...] [STDOUT_HAS <text>...]
#   [ABSENT <glob>...] [REMOVE_AFTER <file>...])
# adds test cli.parser_<name>, run by cli/support/expect.cmake in a scratch directory that the
# COPY fixtures (names relative to cli/fixtures/parser) and the GENERATE inputs are put in.
# STDERR_LINES is the whole stderr, line by line. The arguments are read one by one rather
# than with cmake_parse_arguments, whose lists would split a message at a ";" or merge
# messages across an unbalanced "["; those characters travel encoded.
function(trackline_parser_test name)
  set(keywords CODE ARGS COPY GENERATE STDERR_LINES STDOUT_HAS ABSENT REMOVE_AFTER)
  foreach(keyword ${keywords})
    set(value_${keyword} "")
    set(given_${keyword} FALSE)
  endforeach()
  set(keyword "")
  math(EXPR last "${ARGC} - 1")
  foreach(index RANGE 1 ${last})
    set(argument "${ARGV${index}}")
    if(argument IN_LIST keywords)
      set(keyword "${argument}")
      set(given_${keyword} TRUE)
      continue()
    endif()
    if(keyword STREQUAL "")
      message(FATAL_ERROR "trackline_parser_test(${name}): '${argument}' before any keyword")
    endif()
    if(keyword STREQUAL "STDERR_LINES")
      string(REPLACE ";" "<semicolon>" argument "${argument}")
      string(REPLACE "[" "<lb>" argument "${argument}")
      string(REPLACE "]" "<rb>" argument "${argument}")
    elseif(keyword STREQUAL "COPY")
      set(argument "${TRACKLINE_PARSER_FIXTURES}/${argument}")
    endif()
    if(value_${keyword} STREQUAL "")
      set(value_${keyword} "${argument}")
    else()
      string(APPEND value_${keyword} "|${argument}")
    endif()
  endforeach()
  if(NOT given_CODE)
    message(FATAL_ERROR "trackline_parser_test(${name}): CODE is required")
  endif()
  set(defines -DEXE=$<TARGET_FILE:trackline_cli> -DWORK=${TRACKLINE_CLI_WORK}/parser_${name} -DCODE=${value_CODE})
  foreach(keyword ARGS COPY STDERR_LINES STDOUT_HAS ABSENT REMOVE_AFTER)
    if(given_${keyword})
      list(APPEND defines "-D${keyword}=${value_${keyword}}")
    endif()
  endforeach()
  if(given_GENERATE)
    list(APPEND defines "-DSETUP_SCRIPT=${TRACKLINE_PARSER_FIXTURES}/generate.cmake" "-DSETUP_ARGS=${value_GENERATE}")
  endif()
  add_test(NAME cli.parser_${name}
           COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/support/expect.cmake)
  set_tests_properties(cli.parser_${name} PROPERTIES LABELS cli)
endfunction()

set(P ${TRACKLINE_PARSER_FIXTURES})
# A valid scenario that gives no design model draws this note (and, on `check`, prints the
# resolved scenario on stdout).
set(note_default_vessel
    "trackline: note: controller.model omitted: the design model equals the vessel (K=0.707, T=0.332, alpha=0.001, speed=5)")
set(note_vessel_k_0_8
    "trackline: note: controller.model omitted: the design model equals the vessel (K=0.8, T=0.332, alpha=0.001, speed=5)")

# ---- keys: unknown, duplicate, wrong type; `run` writes nothing -----------------------------
trackline_parser_test(unknown_key CODE 65 COPY unknown_key.yaml ARGS run unknown_key.yaml --out out ABSENT out
  STDERR_LINES "trackline: unknown_key.yaml:4:3: vessel.Tt: unknown key (did you mean 'T'?)")
trackline_parser_test(duplicate_key CODE 65 COPY duplicate_key.yaml ARGS run duplicate_key.yaml --out out ABSENT out
  STDERR_LINES "trackline: duplicate_key.yaml:3:3: vessel.K: duplicate key (first given at line 2, column 3)")
trackline_parser_test(wrong_type CODE 65 COPY wrong_type.yaml ARGS run wrong_type.yaml --out out ABSENT out
  STDERR_LINES "trackline: wrong_type.yaml:2:6: vessel.K: expected a number, got 'fast'")
trackline_parser_test(quoted_number CODE 65 COPY quoted_number.yaml ARGS check quoted_number.yaml
  STDERR_LINES
  "trackline: quoted_number.yaml:2:6: vessel.K: expected a number, got the quoted string \"0.7\" (write numbers without quotes)")

# ---- every independent error at once (docs/scenario-format.md, "Errors and limits") --------
# Four mistakes in four sections: all four, in line order, then their count; `run` writes
# nothing. (The lines are a list, so their ";" is written encoded.)
set(four_errors
    "trackline: four_errors.yaml:3:3: vessel.T: -1 must be finite and > 0 and <= 10000 s (T < 0 is a course-unstable vessel and not supported: its yaw mode grows as exp(-t/T) whenever the rudder saturates)"
    "trackline: four_errors.yaml:5:3: controller.omgea_n: unknown key (did you mean 'omega_n'?)"
    "trackline: four_errors.yaml:7:3: initial.psi: 35 cannot be radians: it must be finite and >= -2π and <= 2π rad (more than a full turn)<semicolon> write `35 deg` for degrees"
    "trackline: four_errors.yaml:9:13: simulation.duration: expected a number, got a list")
trackline_parser_test(four_errors_check CODE 65 COPY four_errors.yaml ARGS check four_errors.yaml
  STDERR_LINES ${four_errors} "trackline: 4 errors")
# An override's error follows the file's.
trackline_parser_test(four_errors_run CODE 65 COPY four_errors.yaml
  ARGS run four_errors.yaml --set controller.k=abc --out out ABSENT out
  STDERR_LINES ${four_errors} "trackline: --set controller.k=abc: controller.k: expected a number, got 'abc'"
  "trackline: 5 errors")

# Fuzz finding F1: yaml-cpp 0.7.0's LoadAll looped for ever, growing, on a top-level ','.
trackline_parser_test(stray_comma CODE 65 COPY stray_comma.yaml ARGS check stray_comma.yaml
  STDERR_LINES "trackline: stray_comma.yaml:2:1: unexpected ',' outside a [...] or {...} list; a scenario is one mapping")

# ---- missing and empty files --------------------------------------------------------------
trackline_parser_test(missing_file CODE 66 ARGS run no_such.yaml --out out ABSENT out
  STDERR_LINES "trackline: cannot read scenario 'no_such.yaml': No such file or directory")
trackline_parser_test(empty_file CODE 65 GENERATE empty.yaml=empty: ARGS check empty.yaml
  STDERR_LINES "trackline: empty.yaml: empty scenario")
trackline_parser_test(comments_only CODE 65 COPY comments_only.yaml ARGS check comments_only.yaml
  STDERR_LINES "trackline: comments_only.yaml: empty scenario")

# ---- binary input: the first bad byte is named, escaped, never echoed ------------------------
# A tar archive of a scenario: "scenario.yaml" (13 bytes) and then NUL padding.
trackline_parser_test(binary_tar CODE 65 GENERATE archive.tar=tar:${P}/valid.yaml ARGS run archive.tar --out out
  ABSENT out STDERR_LINES "trackline: archive.tar:1:14: not a text file (control character 0x00)")
trackline_parser_test(binary_executable CODE 65 GENERATE program.bin=template:${P}/program.bin.in ARGS check program.bin
  STDERR_LINES "trackline: program.bin:1:1: not a text file (control character 0x7f)")
# 4 kB of bytes 167 i mod 256: 0xa7 first, a continuation byte that starts no UTF-8 character.
trackline_parser_test(binary_garbage CODE 65 GENERATE garbage.bin=scrambled:4096 ARGS check garbage.bin
  STDERR_LINES "trackline: garbage.bin:1:1: invalid UTF-8 (byte 0xa7); save the file as UTF-8")
trackline_parser_test(control_character CODE 65 GENERATE control.yaml=template:${P}/control.yaml.in ARGS check control.yaml
  STDERR_LINES "trackline: control.yaml:1:8: not a text file (control character 0x01)")
# A YAML escape may put a control character into a value; the message escapes it again.
trackline_parser_test(escaped_control_in_message CODE 65 COPY escaped_control.yaml ARGS check escaped_control.yaml
  STDERR_LINES
  "trackline: escaped_control.yaml:1:13: vessel.K: expected a number, got the quoted string \"\\x01\" (write numbers without quotes)")

# ---- nesting: 10^5 levels of each kind, refused at the 65th level before yaml-cpp sees it -----
trackline_parser_test(nesting_flow_lists CODE 65 GENERATE flow_lists.yaml=flow-lists:100000 ARGS check flow_lists.yaml
  STDERR_LINES "trackline: flow_lists.yaml:1:65: nested deeper than the limit of 64 levels")
trackline_parser_test(nesting_flow_maps CODE 65 GENERATE flow_maps.yaml=flow-maps:100000 ARGS check flow_maps.yaml
  STDERR_LINES "trackline: flow_maps.yaml:1:65: nested deeper than the limit of 64 levels")
trackline_parser_test(nesting_block_sequences CODE 65 GENERATE block_sequences.yaml=block-sequences:100000
  ARGS check block_sequences.yaml
  STDERR_LINES "trackline: block_sequences.yaml:1:129: nested deeper than the limit of 64 levels")
trackline_parser_test(nesting_complex_keys CODE 65 GENERATE complex_keys.yaml=complex-keys:100000
  ARGS check complex_keys.yaml
  STDERR_LINES "trackline: complex_keys.yaml:1:129: nested deeper than the limit of 64 levels")
# By indentation 10^5 levels would take 5 GB; 1000 (0.5 MB) are refused at line 65 all the same.
trackline_parser_test(nesting_block_mappings CODE 65 GENERATE block_mappings.yaml=block-mappings:1000
  ARGS check block_mappings.yaml
  STDERR_LINES "trackline: block_mappings.yaml:65:65: nested deeper than the limit of 64 levels")
# The limit itself: the top mapping and 63 lists are 64 levels and reach the parser (which
# then finds a list where `name` wants a string); one list more is refused.
trackline_parser_test(nesting_at_limit CODE 65 GENERATE at_limit.yaml=named-flow-lists:63 ARGS check at_limit.yaml
  STDERR_LINES "trackline: at_limit.yaml:1:7: name: expected a string, got a list")
trackline_parser_test(nesting_over_limit CODE 65 GENERATE over_limit.yaml=named-flow-lists:64 ARGS check over_limit.yaml
  STDERR_LINES "trackline: over_limit.yaml:1:70: nested deeper than the limit of 64 levels")
# An override is checked the same way, and a long one is cut in the message.
string(REPEAT "[" 50000 open)
string(REPEAT "]" 50000 close)
string(REPEAT "[" 69 shown)
trackline_parser_test(nesting_override CODE 65 COPY valid.yaml ARGS check valid.yaml --set "name=${open}${close}"
  STDERR_LINES
  "trackline: --set name=${shown}... (100005 bytes): name: the value is not valid YAML: nested deeper than the limit of 64 levels")

# ---- size: refused from its size alone, before a byte is read --------------------------------
trackline_parser_test(size_100_mb CODE 65 GENERATE big.yaml=padded:104857600 ARGS run big.yaml --out out
  ABSENT out REMOVE_AFTER big.yaml
  STDERR_LINES "trackline: big.yaml: file is 104857600 bytes; scenario files are limited to 1048576 bytes")
trackline_parser_test(size_at_limit CODE 0 GENERATE limit.yaml=padded:1048576 ARGS check limit.yaml
  REMOVE_AFTER limit.yaml STDOUT_HAS "name: \"padded\"" STDERR_LINES "${note_default_vessel}")
trackline_parser_test(size_over_limit CODE 65 GENERATE over.yaml=padded:1048577 ARGS check over.yaml
  REMOVE_AFTER over.yaml
  STDERR_LINES "trackline: over.yaml: file is 1048577 bytes; scenario files are limited to 1048576 bytes")

# ---- byte order mark and line ends: accepted, and positions are still right --------------------
trackline_parser_test(bom CODE 0 GENERATE bom.yaml=template:${P}/bom.yaml.in ARGS check bom.yaml
  STDOUT_HAS "name: \"bom\"" "  K: 0.8" STDERR_LINES "${note_vessel_k_0_8}")
trackline_parser_test(bom_error CODE 65 GENERATE bom_error.yaml=template:${P}/bom_error.yaml.in ARGS check bom_error.yaml
  STDERR_LINES "trackline: bom_error.yaml:1:10: vessel.Kx: unknown key (did you mean 'K'?)")
trackline_parser_test(crlf CODE 0 GENERATE crlf.yaml=template-crlf:${P}/crlf.yaml.in ARGS check crlf.yaml
  STDOUT_HAS "name: \"crlf\"" "  K: 0.8" STDERR_LINES "${note_vessel_k_0_8}")
# The value is 'fast', not 'fast\r': the carriage return belongs to the line end.
trackline_parser_test(crlf_error CODE 65 GENERATE crlf_error.yaml=template-crlf:${P}/crlf_error.yaml.in
  ARGS check crlf_error.yaml STDERR_LINES "trackline: crlf_error.yaml:3:6: vessel.K: expected a number, got 'fast'")
trackline_parser_test(bom_crlf_error CODE 65 GENERATE bom_crlf_error.yaml=template-crlf:${P}/bom_crlf_error.yaml.in
  ARGS check bom_crlf_error.yaml
  STDERR_LINES "trackline: bom_crlf_error.yaml:3:3: vessel.Tt: unknown key (did you mean 'T'?)")
# yaml-cpp does not end a line at a lone CR, so such a file is refused rather than misread.
trackline_parser_test(lone_cr CODE 65 GENERATE old_mac.yaml=template:${P}/old_mac.yaml.in ARGS check old_mac.yaml
  STDERR_LINES
  "trackline: old_mac.yaml:1:14: a carriage return without a line feed (old Mac line ends); use LF or CR LF")

# ---- encoding: UTF-8 only; columns count bytes, as yaml-cpp's do ---------------------------------
trackline_parser_test(invalid_utf8_latin1 CODE 65 GENERATE latin1.yaml=template:${P}/latin1.yaml.in ARGS check latin1.yaml
  STDERR_LINES "trackline: latin1.yaml:1:10: invalid UTF-8 (byte 0xe9); save the file as UTF-8")
trackline_parser_test(invalid_utf8_overlong CODE 65 GENERATE overlong.yaml=template:${P}/overlong.yaml.in
  ARGS check overlong.yaml STDERR_LINES "trackline: overlong.yaml:1:7: invalid UTF-8 (byte 0xc0); save the file as UTF-8")
trackline_parser_test(invalid_utf8_surrogate CODE 65 GENERATE surrogate.yaml=template:${P}/surrogate.yaml.in
  ARGS check surrogate.yaml
  STDERR_LINES "trackline: surrogate.yaml:1:7: invalid UTF-8 (byte 0xed); save the file as UTF-8")
trackline_parser_test(invalid_utf8_truncated CODE 65 GENERATE truncated.yaml=template:${P}/truncated.yaml.in
  ARGS check truncated.yaml
  STDERR_LINES "trackline: truncated.yaml:1:7: invalid UTF-8 (byte 0xe2); save the file as UTF-8")
trackline_parser_test(utf16 CODE 65 GENERATE utf16.yaml=template:${P}/utf16.yaml.in ARGS check utf16.yaml
  STDERR_LINES "trackline: utf16.yaml:1:1: UTF-16 text; scenario files must be UTF-8")
# "ü" is two bytes: 'vessl' is at byte column 17 (character column 16).
trackline_parser_test(utf8_columns_are_bytes CODE 65 COPY utf8_columns.yaml ARGS check utf8_columns.yaml
  STDERR_LINES "trackline: utf8_columns.yaml:1:17: vessl: unknown key (did you mean 'vessel'?)")

# ---- degrees written where radians go: refused, the degrees suggested (exit 65) ----------------
trackline_parser_test(degrees_refused CODE 65 COPY degrees.yaml ARGS check degrees.yaml
  STDERR_LINES
  "trackline: degrees.yaml:3:3: initial.psi: 90 cannot be radians: it must be finite and >= -2π and <= 2π rad (more than a full turn); write `90 deg` for degrees")
# ... and with the unit, read as degrees and printed back as given.
trackline_parser_test(degrees_with_unit CODE 0 COPY degrees.yaml ARGS check degrees.yaml --set "initial.psi=90 deg"
  STDOUT_HAS "psi: 90 deg" STDERR_LINES "${note_default_vessel}")

# ---- warnings: valid, exit 0, one line each ------------------------------------------------------
trackline_parser_test(heading_wrap_warning CODE 0 COPY degrees.yaml ARGS check degrees.yaml --set initial.psi=4
  STDOUT_HAS "psi: -2.2831853071795862"
  STDERR_LINES "${note_default_vessel}"
  "trackline: warning: --set initial.psi=4: initial.psi: 4 rad is outside [-pi, pi]: wrapped to -2.2831853071795862 rad, the same heading (otherwise the vessel turns a full circle)")

# ---- the sine list --------------------------------------------------------------------------------
# A left-out amplitude or frequency is refused at the item (issue 12: it was a warning, and
# the item was surely a mistake). A left-out phase is the usual 0 and draws nothing.
trackline_parser_test(sine_missing_frequency CODE 65 COPY sine_missing_frequency.yaml ARGS check sine_missing_frequency.yaml
  STDERR_LINES
  "trackline: sine_missing_frequency.yaml:3:7: disturbance.sine[0].frequency: is missing: without it the item is the constant amplitude * sin(phase), not a sine wave (give it, or remove the item)")
trackline_parser_test(sine_missing_frequency_override CODE 65 COPY valid.yaml
  ARGS check valid.yaml --set "disturbance.sine=[{frequency: 0.1}]"
  STDERR_LINES
  "trackline: --set disturbance.sine=[{frequency: 0.1}]: disturbance.sine[0].amplitude: is missing: without it the item adds nothing (give it, or remove the item)")
trackline_parser_test(sine_missing_phase CODE 0 COPY sine_missing_phase.yaml ARGS check sine_missing_phase.yaml
  STDOUT_HAS "amplitude: 1" "frequency: 2" "phase: 0" STDERR_LINES "${note_default_vessel}")
trackline_parser_test(sine_empty_value CODE 65 COPY sine_empty_value.yaml ARGS check sine_empty_value.yaml
  STDERR_LINES
  "trackline: sine_empty_value.yaml:3:24: disturbance.sine[0].frequency: expected a number, got null (an empty value)")
