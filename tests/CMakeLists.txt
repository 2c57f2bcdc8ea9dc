find_package(GTest REQUIRED)
# Eigen is a test-only dependency: eigenvalues of the linearised closed loop (the core itself
# depends on the standard library and SLEEF only).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(GoogleTest)
# Seed and size of the randomised property families. These are only the defaults: the
# environment variables of the same names override them when the tests run, e.g.
#   TRACKLINE_TEST_SEED=7 TRACKLINE_TEST_CASES=200 ctest --test-dir build -L property
set(TRACKLINE_TEST_SEED "20180601" CACHE STRING "Default seed of the randomised property tests")
set(TRACKLINE_TEST_CASES "4" CACHE STRING "Default number of cases per randomised property test")
# TRACKLINE_CHECK_INVARIANTS=1: every simulation the suite runs is checked at every step by
# the invariant harness (include/trackline/sim/invariants.hpp); a violation aborts the test.
set(TRACKLINE_TEST_ENVIRONMENT TRACKLINE_CHECK_INVARIANTS=1)

# Helpers shared by the test binaries (tests/support/): the seed and size of the randomised
# families, the counting operator new, the registry as test types, the sampled-mode loop.
add_library(trackline_test_support OBJECT support/allocation_counter.cpp)
target_include_directories(trackline_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trackline_test_support PUBLIC trackline GTest::gtest PRIVATE trackline_warnings)
target_compile_definitions(trackline_test_support PUBLIC
  TRACKLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRACKLINE_TEST_SEED_DEFAULT=${TRACKLINE_TEST_SEED}u
  TRACKLINE_TEST_CASES_DEFAULT=${TRACKLINE_TEST_CASES})

# One binary per kind, so that `ctest -L unit` (a few seconds) is the inner loop:
#   unit        tests/unit: one header at a time, validation tables, closed forms
#   property    tests/property: contracts over every registered controller, seeded families
#   regression  tests/regression: golden values and the paper's Table 2
#   long        tests/long: ten million steps
# (the io library's unit tests carry `unit` too; tests/cli/*.cmake label theirs `cli`.)
#
# Unity builds (with TRACKLINE_UNITY_BUILD, CMakeLists.txt): each binary's test files compile in
# batches of TRACKLINE_TEST_UNITY_BATCH (0: one at a time), so that GoogleTest and the library's
# headers are parsed and instantiated once a batch, not once a file (docs/reliability.md section
# 7 has the CPU seconds and why this size). Each test file keeps its helpers in a namespace named
# after the file (test_rk4.cpp: `namespace test_rk4`), not in the anonymous namespace, which is
# one namespace for the whole batch: two files' `pi` or `run()` would clash.
set(TRACKLINE_TEST_UNITY_BATCH "8" CACHE STRING "Test files per unity batch (0: no unity build of the tests)")
function(trackline_test_unity_build target)
  if(TRACKLINE_UNITY_BUILD AND TRACKLINE_TEST_UNITY_BATCH GREATER 0)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${TRACKLINE_TEST_UNITY_BATCH})
  endif()
endfunction()
function(trackline_test_binary kind)
  file(GLOB sources CONFIGURE_DEPENDS ${kind}/test_*.cpp)
  add_executable(trackline_${kind}_tests ${sources})
  trackline_test_unity_build(trackline_${kind}_tests)
  # Under ASan at -O1 (make test-sanitize), GCC 12 reports std::function members of std::regex's
  # NFA states as maybe uninitialised (<regex>, test_bounds_once.cpp and test_layout.cpp): a false
  # positive inside libstdc++, which the Release build's -O3 does not report. The test binaries
  # only; the libraries and the CLI keep the warning under the sanitizers too.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
    target_compile_options(trackline_${kind}_tests PRIVATE -Wno-maybe-uninitialized)
  endif()
  target_link_libraries(trackline_${kind}_tests PRIVATE trackline_test_support trackline Eigen3::Eigen
                        GTest::gtest GTest::gtest_main trackline_warnings)
  gtest_discover_tests(trackline_${kind}_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT ${TRACKLINE_TEST_ENVIRONMENT} LABELS ${kind})
endfunction()
foreach(kind unit property regression long)
  trackline_test_binary(${kind})
endforeach()

# Every field row's C++ member is spelled as its scenario key (the naming rule in
# core/fields.hpp): tests/tools/check_field_names.py reads every table in include/, src/ and
# tests/parts/ (standard library Python only) and fails on a mismatch or on a row it cannot read.
add_test(NAME tools.field_names COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_field_names.py
                                        ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.field_names PROPERTIES LABELS unit)

# The batch engine's AVX2 and AVX-512F entries leave no function of their lane types out of
# line (tests/tools/check_lane_inlining.py says why that matters).
add_test(NAME tools.lane_inlining
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_lane_inlining.py $<TARGET_OBJECTS:trackline>
         COMMAND_EXPAND_LISTS)
set_tests_properties(tools.lane_inlining PROPERTIES LABELS unit)

# Regenerates the golden Table 2 ITAE values (see regression/make_golden.cpp for the command).
add_executable(trackline_make_golden regression/make_golden.cpp)
target_link_libraries(trackline_make_golden PRIVATE trackline trackline_warnings)

if(TRACKLINE_BUILD_APP)
  file(GLOB TRACKLINE_IO_TESTS CONFIGURE_DEPENDS io/*.cpp)
  if(TRACKLINE_IO_TESTS)
    add_executable(trackline_io_tests ${TRACKLINE_IO_TESTS})
    trackline_test_unity_build(trackline_io_tests)
    target_link_libraries(trackline_io_tests PRIVATE trackline_io GTest::gtest GTest::gtest_main)
    # test_mat.cpp reads the MAT files back through libmatio itself.
    target_link_libraries(trackline_io_tests PRIVATE PkgConfig::MATIO)
    target_compile_definitions(trackline_io_tests PRIVATE TRACKLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(trackline_io_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    gtest_discover_tests(trackline_io_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT ${TRACKLINE_TEST_ENVIRONMENT} LABELS "unit;io")
  endif()
  # The registries with a test-only vessel, path and controller (tests/parts/test_parts.hpp):
  # a second build of the core, which the sanitizer build leaves out (Makefile).
  option(TRACKLINE_BUILD_TEST_PARTS "Build the test-only parts' second build of the core (tests/parts)" ON)
  if(TRACKLINE_BUILD_TEST_PARTS)
    include(parts/parts.cmake)
  endif()
  include(install/install_tests.cmake)
  # Runs a command and checks its peak RSS (the readers' memory bound, reader_bounds_tests.cmake).
  add_executable(trackline_peak_rss support/peak_rss.cpp)
  file(GLOB TRACKLINE_CLI_TESTS CONFIGURE_DEPENDS cli/*.cmake)
  foreach(f ${TRACKLINE_CLI_TESTS})
    include(${f})
  endforeach()
endif()

# Regenerates tests/regression/reference_runs.csv (see regression/make_reference_runs.cpp).
add_executable(trackline_make_reference_runs regression/make_reference_runs.cpp)
target_link_libraries(trackline_make_reference_runs PRIVATE trackline trackline_warnings)
