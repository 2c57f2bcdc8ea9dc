# Fuzz targets (fuzz/README.md). Each target is one source defining LLVMFuzzerTestOneInput:
# - the normal build links it with replay_main.cpp and CTest replays the committed corpus
#   fuzz/corpus/<target> (tests fuzz.replay.<target>, label "fuzz");
# - with TRACKLINE_FUZZ=ON and clang++-14 it is linked with libFuzzer instead
#   (trackline_fuzz_<target>, run by `make fuzz`); the libraries are then instrumented too.
set(TRACKLINE_FUZZ_TARGETS scenario_parser controller_step sweep_spec merge_input json_reader)
set(trackline_fuzz_libs_scenario_parser trackline_scenario)
set(trackline_fuzz_libs_controller_step trackline)
set(trackline_fuzz_libs_sweep_spec trackline_study)
set(trackline_fuzz_libs_merge_input trackline_study)
set(trackline_fuzz_libs_json_reader trackline_scenario)
# The targets that need the app build's libraries (trackline_scenario and up).
set(TRACKLINE_FUZZ_APP_TARGETS scenario_parser sweep_spec merge_input json_reader)

if(TRACKLINE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRACKLINE_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # UBSan reports are fatal, as in `make test-sanitize`; float-cast-overflow is not in "undefined".
  set(TRACKLINE_FUZZ_SANITIZERS address,undefined,float-cast-overflow)
  foreach(lib trackline trackline_scenario trackline_output trackline_study)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,${TRACKLINE_FUZZ_SANITIZERS}
                           -fno-sanitize-recover=all -fno-omit-frame-pointer)
  endforeach()
  foreach(target ${TRACKLINE_FUZZ_TARGETS})
    add_executable(trackline_fuzz_${target} ${target}.cpp)
    target_link_libraries(trackline_fuzz_${target} PRIVATE ${trackline_fuzz_libs_${target}} trackline_warnings)
    target_compile_options(trackline_fuzz_${target} PRIVATE -fsanitize=fuzzer,${TRACKLINE_FUZZ_SANITIZERS}
                           -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(trackline_fuzz_${target} PRIVATE -fsanitize=fuzzer,${TRACKLINE_FUZZ_SANITIZERS})
  endforeach()
else()
  # replay_main.cpp is the same object for every target: compiled once (docs/reliability.md
  # section 7), not once per target.
  add_library(trackline_fuzz_replay_main OBJECT replay_main.cpp)
  target_link_libraries(trackline_fuzz_replay_main PRIVATE trackline_options trackline_warnings)
  foreach(target ${TRACKLINE_FUZZ_TARGETS})
    if(target IN_LIST TRACKLINE_FUZZ_APP_TARGETS AND NOT TRACKLINE_BUILD_APP)
      continue()  # trackline_scenario and trackline_study are part of the app build
    endif()
    add_executable(trackline_fuzz_replay_${target} ${target}.cpp)
    target_link_libraries(trackline_fuzz_replay_${target} PRIVATE ${trackline_fuzz_libs_${target}} trackline_warnings
                          trackline_fuzz_replay_main)
    add_test(NAME fuzz.replay.${target}
             COMMAND trackline_fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz TIMEOUT 120)
  endforeach()
endif()
