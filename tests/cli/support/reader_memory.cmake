# The memory bound of the readers (docs/reliability.md, section 11): generates the largest
# input of KIND that the limits admit, runs trackline on it under trackline_peak_rss and
# requires exit code CODE and a peak RSS under LIMIT_MB. A memory check, not a timing.
#   cmake -DEXE=trackline -DRSS=trackline_peak_rss -DWORK=dir -DKIND=spec|spec_zeros|scenario|scenario_zeros|manifest|shard
#         -DSOURCE=repo -DCODE=n -DLIMIT_MB=200 -P reader_memory.cmake
cmake_minimum_required(VERSION 3.23)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(MiB 1048576)
# `count` copies of `item` joined by ", ", the count chosen so that `prefix`, the items and
# `suffix` fill `bytes` as closely as whole items allow.
function(fill out prefix item suffix bytes)
  string(LENGTH "${prefix}${suffix}" fixed)
  string(LENGTH "${item}, " each)
  math(EXPR count "(${bytes} - ${fixed}) / ${each}")
  string(REPEAT "${item}, " ${count} items)
  string(REGEX REPLACE ", $" "" items "${items}")
  set(${out} "${prefix}${items}${suffix}" PARENT_SCOPE)
endfunction()

# `count` copies of `item` joined by ", ", between `prefix` and `suffix`.
function(repeat out prefix item suffix count)
  string(REPEAT "${item}, " ${count} items)
  string(REGEX REPLACE ", $" "" items "${items}")
  set(${out} "${prefix}${items}${suffix}" PARENT_SCOPE)
endfunction()

file(COPY ${SOURCE}/scenarios/paper-case3.yaml DESTINATION ${WORK})
# A sine is 7 values (a mapping, 3 keys, 3 numbers); the rest of each file below is at most
# 20, so that these are the most sines the values limit (scenario_max_values, 100,000) admits.
set(sines 14280)
if(KIND STREQUAL "spec")
  # A spec whose `set` holds one list of 14,280 sines (a 140 KB one with 4,000 took 3.4 GB);
  # two steps a case, so that the run itself is short.
  repeat(text "base: paper-case3.yaml\nset:\n  simulation.duration: 0.02\n  disturbance.sine: ["
         "{amplitude: 0.01, frequency: 0.1, phase: 0}" "]\ngrid:\n  vessel.K: [0.7]\n" ${sines})
  file(WRITE ${WORK}/big.yaml "${text}")
  set(args sweep big.yaml --out out --no-figures)
elseif(KIND STREQUAL "spec_zeros")
  # The densest spec: a `set` list of 99,980 values, parsed as the spec and again as the
  # override (refused then: a sine is a mapping).
  repeat(text "base: paper-case3.yaml\nset:\n  disturbance.sine: [" "0" "]\ngrid:\n  vessel.K: [0.7]\n" 99980)
  file(WRITE ${WORK}/big.yaml "${text}")
  set(args sweep big.yaml --out out --no-figures)
elseif(KIND STREQUAL "scenario")
  # The paper's vessel with a flow list of 14,280 sines, checked.
  repeat(text "vessel: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}\ndisturbance:\n  sine: ["
         "{amplitude: 0.01, frequency: 0.1, phase: 0}" "]\n" ${sines})
  file(WRITE ${WORK}/big.yaml "${text}")
  set(args check big.yaml)
elseif(KIND STREQUAL "scenario_zeros")
  # 1 MiB of `0,0,...` (524,000 values): refused by the count before a node is built.
  fill(text "vessel: {K: 0.707}\nx: [" "0" "]\n" ${MiB})
  file(WRITE ${WORK}/big.yaml "${text}")
  set(args check big.yaml)
elseif(KIND STREQUAL "manifest")
  # An 8 MiB manifest (the limit) with 199,985 elements (the limit is 200,000): 99,990 empty
  # objects (the densest in memory) and their commas, the rest one long string.
  repeat(items "{\"format\": \"trackline-manifest/1\", \"command\": \"run\", \"x\": [" "{}" "], " 99990)
  string(LENGTH "${items}" used)
  math(EXPR pad "8388608 - ${used} - 10")
  string(REPEAT "x" ${pad} padding)
  file(WRITE ${WORK}/manifest.json "${items}\"y\": \"${padding}\"}")
  set(args run --from manifest.json --out out)
elseif(KIND STREQUAL "shard")
  # A shard.json with 199,980 parameters (199,990 elements; the limit is 200,000), and its
  # rows.json.
  repeat(text "{\"format\": \"trackline-sweep-shard/1\", \"spec_hash\": \"0\", \"trackline_version\": \"0\", \"cases\": 1, \"controllers\": [\"tlc\"], \"shard\": 0, \"shards\": 1, \"rows\": 0, \"parameters\": ["
       "\"a\"" "]}" 199980)
  file(WRITE ${WORK}/d/shard.json "${text}")
  file(WRITE ${WORK}/d/rows.json "{\"format\": \"trackline-sweep-rows/1\", \"spec_hash\": \"0\", \"rows\": []}")
  set(args merge d --out out --no-figures)
else()
  message(FATAL_ERROR "reader_memory.cmake: unknown KIND ${KIND}")
endif()
execute_process(COMMAND ${RSS} ${LIMIT_MB} ${EXE} ${args} WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${KIND}: exit ${code}\n${err}")
file(REMOVE_RECURSE ${WORK})  # the generated inputs are large
if(code EQUAL 99)
  message(FATAL_ERROR "${KIND}: the peak RSS exceeded ${LIMIT_MB} MB")
endif()
if(NOT code EQUAL CODE)
  message(FATAL_ERROR "${KIND}: exit ${code}, expected ${CODE}")
endif()
if(NOT err MATCHES "peak RSS: [0-9]+ kB")
  message(FATAL_ERROR "${KIND}: no peak RSS reported")
endif()
