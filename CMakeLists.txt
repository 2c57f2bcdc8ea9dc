cmake_minimum_required(VERSION 3.23)
project(trackline VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Path-following control and simulation of underactuated USVs")
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: the static libraries are linked into the Python
# extension module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRACKLINE_BUILD_TESTS "Build the test suite" ON)
option(TRACKLINE_BUILD_APP "Build the trackline command-line tool" ON)
option(TRACKLINE_BUILD_BENCH "Build the benchmarks" OFF)
option(TRACKLINE_FUZZ "Build the libFuzzer targets in fuzz/ (clang++-14; see fuzz/README.md)" OFF)

# A compiler cache when one is installed (Debian's ccache): rebuilds of the same sources with the
# same flags (another build directory, a worktree, a rerun) cost a lookup. Not installed by the
# Makefile (a first build gains nothing from an empty cache); .ci/run installs it and keeps its
# cache between runs (docs/reliability.md section 7).
find_program(TRACKLINE_CCACHE ccache)
if(TRACKLINE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${TRACKLINE_CCACHE})
endif()

# Deterministic floating point: no contraction into FMA, no fast-math; portable x86-64.
# -fno-math-errno only stops libm calls from setting errno (results are unchanged), which lets
# the compiler treat sin, cos and exp as pure: it merges sin and cos of one angle into sincos.
# The glue (the scenario reader and writer, the CLI; target property TRACKLINE_GLUE) compiles at
# TRACKLINE_GLUE_OPTIMIZE: it reads files of at most 100 kB and parses a command line, and -O1
# compiles it about a third faster than -O3 (docs/reliability.md section 7, "CI's time"), which is
# a sixth of a first `make reproduce`'s build. The simulation, the outputs and the studies keep
# -O3. Floating point is the same at every level (no contraction, no fast-math: the determinism
# check compares the -O3 build's outputs with the -O1 sanitizer build's, byte for byte).
set(TRACKLINE_OPTIMIZE "-O3" CACHE STRING "Optimisation flag of Release builds")
set(TRACKLINE_GLUE_OPTIMIZE "-O1" CACHE STRING "Optimisation flag of the Release build's scenario reader and CLI")
add_library(trackline_options INTERFACE)
target_compile_options(trackline_options INTERFACE
  -ffp-contract=off -fno-fast-math -fno-math-errno
  $<$<CONFIG:Release>:$<IF:$<BOOL:$<TARGET_PROPERTY:TRACKLINE_GLUE>>,${TRACKLINE_GLUE_OPTIMIZE},${TRACKLINE_OPTIMIZE}>>)
add_library(trackline_warnings INTERFACE)
# -Wno-restrict: GCC 12 at -O3 reports a false positive inside std::string (GCC bug 105651).
# -Werror=switch-enum: a switch over an enumeration lists every value, even with a default, so
# that a value added and forgotten fails to compile instead of falling back (issue 22).
target_compile_options(trackline_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                       -Wswitch-enum -Werror=switch-enum -Werror=switch
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# ---- version: project() above is the one place it is set --------------------------------
# trackline/version.hpp carries the version; trackline::build_revision() the git revision,
# rewritten at every build by cmake/revision.cmake (only when it changed).
set(TRACKLINE_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
configure_file(cmake/version.hpp.in ${TRACKLINE_GENERATED_INCLUDE}/trackline/version.hpp @ONLY)
set(TRACKLINE_REVISION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp)
set(TRACKLINE_REVISION_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -DOUTPUT=${TRACKLINE_REVISION_SOURCE} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/revision.cmake)
execute_process(COMMAND ${TRACKLINE_REVISION_COMMAND})
add_custom_target(trackline_revision COMMAND ${TRACKLINE_REVISION_COMMAND} BYPRODUCTS ${TRACKLINE_REVISION_SOURCE}
                  COMMENT "trackline: git revision")

# ---- core library: the standard library only -------------------------------------------
# simulate(const Scenario&) is compiled once per registered vessel (src/sim/simulate_vessel.hpp),
# each in a unit of its own so that they build in parallel: TRACKLINE_VESSEL_UNITS units, those
# past the registry's end empty; a registry longer than this fails to compile (static_assert).
set(TRACKLINE_VESSEL_UNITS 5)
set(TRACKLINE_SIMULATE_UNITS)
set(TRACKLINE_BATCH_UNITS)
math(EXPR last_vessel_unit "${TRACKLINE_VESSEL_UNITS} - 1")
foreach(TRACKLINE_VESSEL_INDEX RANGE ${last_vessel_unit})
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/generated/simulate_vessel_${TRACKLINE_VESSEL_INDEX}.cpp)
  configure_file(src/sim/simulate_vessel.cpp.in ${unit} @ONLY)
  list(APPEND TRACKLINE_SIMULATE_UNITS ${unit})
  # simulate_batch(scenarios)'s groups on the same model (src/sim/batch_vessel.hpp).
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/generated/batch_vessel_${TRACKLINE_VESSEL_INDEX}.cpp)
  configure_file(src/sim/batch_vessel.cpp.in ${unit} @ONLY)
  list(APPEND TRACKLINE_BATCH_UNITS ${unit})
endforeach()
# The core sources, as a list: tests/parts builds them again with test-only parts registered.
# The lane math (core/lanes.hpp): the SSE2 kernels and the dispatch, and the AVX and AVX-512
# kernels, each file compiled for its instruction set (no FMA) and called only on a machine
# that has it. Compiled alone (outside the unity batches): their flags are their own.
set(TRACKLINE_LANE_MATH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/core/lane_math.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/core/lane_math_avx.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/core/lane_math_avx512.cpp)
# (A function: source properties belong to a directory, and tests/parts builds the core again.)
function(trackline_lane_math_flags)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/lane_math_avx.cpp PROPERTIES COMPILE_OPTIONS -mavx)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/lane_math_avx512.cpp PROPERTIES COMPILE_OPTIONS -mavx512f)
endfunction()
trackline_lane_math_flags()
set(TRACKLINE_CORE_SOURCES
  ${TRACKLINE_REVISION_SOURCE}
  src/core/error.cpp
  src/plant/mariner.cpp
  src/plant/container.cpp
  src/plant/otter.cpp
  src/core/fields.cpp
  src/core/quantity.cpp
  src/core/fields_markdown.cpp
  src/core/vessel_params.cpp
  src/core/random.cpp
  ${TRACKLINE_LANE_MATH_SOURCES}
  src/plant/nomoto.cpp
  src/plant/disturbance.cpp
  src/plant/vessel_type.cpp
  src/plant/sea.cpp
  src/plant/environment.cpp
  src/guidance/straight_line.cpp
  src/guidance/waypoint_route.cpp
  src/guidance/circle_path.cpp
  src/guidance/spline_path.cpp
  src/guidance/path_params.cpp
  src/guidance/geo_reference.cpp
  src/core/step_bound.cpp
  src/control/controller.cpp
  src/control/connection.cpp
  src/control/sold.cpp
  src/control/tlc.cpp
  src/control/ndo_tlc.cpp
  src/control/fuzzy.cpp
  src/control/lyapunov.cpp
  src/control/fdo_tlc.cpp
  src/control/los_pid.cpp
  src/control/design.cpp
  src/sim/scenario.cpp
  src/sim/gain_design.cpp
  src/guidance/path_sketch.cpp
  ${TRACKLINE_SIMULATE_UNITS}
  src/sim/batch.cpp
  ${TRACKLINE_BATCH_UNITS}
  src/sim/manoeuvre.cpp
  src/sim/invariants.cpp
  src/paper/qiu2018.cpp)
# Unity builds of the libraries and the CLI: CMake compiles their sources in batches of 8
# (UNITY_BUILD), so that the headers every source includes (the field tables, the registries,
# yaml-cpp, nlohmann, CLI11) are parsed and instantiated once a batch, not once a file
# (docs/reliability.md section 7 has the CPU seconds). Left out of the batches: the per-vessel
# simulate units (one heavy instantiation each, built in parallel by design), and two sources
# whose file-local helpers share a name with another's (container.cpp's hydrodynamic constants
# and mariner.cpp's; los_pid.cpp's field() and the core's). Every build CI makes uses the
# batches (the ThreadSanitizer build did not until 2026-12-25: 454 CPU s source by source,
# docs/reliability.md section 7). -DTRACKLINE_UNITY_BUILD=OFF compiles each source alone: for
# editing one source at a time (a change then recompiles that file, not its batch), and the way
# to find a source that misses an include and compiles only after another of its batch.
option(TRACKLINE_UNITY_BUILD "Compile the libraries' and the CLI's sources in batches (CMake UNITY_BUILD)" ON)
set(TRACKLINE_UNITY_EXCLUDED ${TRACKLINE_SIMULATE_UNITS} ${TRACKLINE_BATCH_UNITS} ${TRACKLINE_LANE_MATH_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/batch.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/plant/container.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/control/los_pid.cpp)
function(trackline_unity_build target)
  if(TRACKLINE_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    set_source_files_properties(${TRACKLINE_UNITY_EXCLUDED} TARGET_DIRECTORY ${target}
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endfunction()
add_library(trackline ${TRACKLINE_CORE_SOURCES})
add_library(trackline::trackline ALIAS trackline)
trackline_unity_build(trackline)
add_dependencies(trackline trackline_revision)
target_include_directories(trackline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${TRACKLINE_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(trackline PUBLIC cxx_std_20)
target_include_directories(trackline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/sim)
target_link_libraries(trackline PUBLIC $<BUILD_INTERFACE:trackline_options> PRIVATE $<BUILD_INTERFACE:trackline_warnings>)
# SLEEF (Debian's libsleef-dev): the deterministic elementary functions of the per-step code
# (core/math.hpp, docs/model.md M0a), called inline from the headers, so the core's users link
# it too: as -lsleef (Debian ships no CMake package for it), which the installed package and
# trackline.pc name the same way.
find_path(TRACKLINE_SLEEF_INCLUDE_DIR sleef.h REQUIRED)
find_library(TRACKLINE_SLEEF_LIBRARY NAMES sleef REQUIRED)
target_include_directories(trackline SYSTEM PUBLIC $<BUILD_INTERFACE:${TRACKLINE_SLEEF_INCLUDE_DIR}>)
target_link_libraries(trackline PUBLIC $<BUILD_INTERFACE:${TRACKLINE_SLEEF_LIBRARY}> $<INSTALL_INTERFACE:sleef>)
# Under AddressSanitizer (make test-sanitize) the per-vessel simulate units are compiled without
# its use-after-scope check, which took 31 of their 70 CPU s each (GCC 12, -O1; ASan alone 58,
# UBSan alone 32, docs/reliability.md section 7): their code is the step's arithmetic on values
# and references that live for the whole run. Every other source keeps the check (the readers,
# writers and the CLI, where string views and references to temporaries are), and the same loop
# templates keep it where a test instantiates them itself (simulate_with, the runner's tests).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,-]*address")
  set_source_files_properties(${TRACKLINE_SIMULATE_UNITS} PROPERTIES COMPILE_OPTIONS -fno-sanitize-address-use-after-scope)
endif()

# ---- io: three libraries outside the core, one folder each ------------------------------
# scenario: the strict YAML reader and the scenario files (yaml-cpp); output: atomic files,
# CSV, JSON, gnuplot figures, reports (nlohmann-json); study: sweeps, the portable random
# numbers, parallel_for, statistics, shards and merge. trackline::io links all three.
if(TRACKLINE_BUILD_APP)
  find_package(yaml-cpp REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
  # geo: WGS84 latitude/longitude and the local tangent plane (model.md M88) over GeographicLib
  # (Debian's libgeographiclib-dev, a static library: linked by name, as trackline-io.pc
  # says); the scenario reader's geodetic paths and route files (pugixml, Debian's
  # libpugixml-dev, also by name) and the GeoJSON and GPX outputs use it.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GEOGRAPHICLIB REQUIRED geographiclib)
  find_path(TRACKLINE_PUGIXML_INCLUDE pugixml.hpp REQUIRED)
  find_library(TRACKLINE_PUGIXML_LIBRARY NAMES pugixml REQUIRED)
  file(GLOB TRACKLINE_GEO_SOURCES CONFIGURE_DEPENDS src/geo/*.cpp)
  add_library(trackline_geo ${TRACKLINE_GEO_SOURCES})
  add_library(trackline::geo ALIAS trackline_geo)
  target_include_directories(trackline_geo PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIRS})
  target_link_libraries(trackline_geo PUBLIC trackline PRIVATE $<BUILD_INTERFACE:trackline_warnings> GeographicLib)

  file(GLOB TRACKLINE_SCENARIO_SOURCES CONFIGURE_DEPENDS src/scenario/*.cpp)
  add_library(trackline_scenario ${TRACKLINE_SCENARIO_SOURCES})
  add_library(trackline::scenario ALIAS trackline_scenario)
  trackline_unity_build(trackline_scenario)
  set_target_properties(trackline_scenario PROPERTIES TRACKLINE_GLUE ON)
  # nlohmann: the strict JSON reader of every JSON input (scenario/json_reader.hpp).
  target_link_libraries(trackline_scenario PUBLIC trackline trackline_geo yaml-cpp nlohmann_json::nlohmann_json
                        PRIVATE $<BUILD_INTERFACE:trackline_warnings> pugixml)
  target_include_directories(trackline_scenario PRIVATE ${TRACKLINE_PUGIXML_INCLUDE})

  file(GLOB TRACKLINE_OUTPUT_SOURCES CONFIGURE_DEPENDS src/output/*.cpp)
  add_library(trackline_output ${TRACKLINE_OUTPUT_SOURCES})
  add_library(trackline::output ALIAS trackline_output)
  trackline_unity_build(trackline_output)
  # OpenSSL's libcrypto: the SHA-256 of every file a manifest lists (output/manifest.hpp).
  find_package(OpenSSL REQUIRED COMPONENTS Crypto)
  # libmatio (Debian's libmatio-dev): the MAT files of --format mat (output/mat.hpp); private,
  # no trackline header exposes it. Loaded by its soname at the first MAT file (dlopen), not
  # linked: its HDF5, curl and GnuTLS dependencies would slow every start (src/output/mat.cpp).
  pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
  find_library(TRACKLINE_MATIO_LIBRARY NAMES matio HINTS ${MATIO_LIBRARY_DIRS} REQUIRED)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${TRACKLINE_MATIO_LIBRARY} OUTPUT_VARIABLE matio_headers)
  if(NOT matio_headers MATCHES "SONAME +([^ \n]+)")
    message(FATAL_ERROR "cannot read the soname of ${TRACKLINE_MATIO_LIBRARY} (objdump -p)")
  endif()
  set(TRACKLINE_MATIO_SONAME ${CMAKE_MATCH_1})
  target_link_libraries(trackline_output PUBLIC trackline trackline_geo nlohmann_json::nlohmann_json
                        PRIVATE $<BUILD_INTERFACE:trackline_warnings> OpenSSL::Crypto ${CMAKE_DL_LIBS} pugixml)
  # pugixml: the GPX tracks (output/geo_files.hpp) are written through it, as the routes are read.
  target_include_directories(trackline_output PRIVATE ${TRACKLINE_PUGIXML_INCLUDE})
  target_include_directories(trackline_output PRIVATE ${MATIO_INCLUDE_DIRS})
  target_compile_definitions(trackline_output PRIVATE TRACKLINE_MATIO_SONAME="${TRACKLINE_MATIO_SONAME}")

  file(GLOB TRACKLINE_STUDY_SOURCES CONFIGURE_DEPENDS src/study/*.cpp)
  add_library(trackline_study ${TRACKLINE_STUDY_SOURCES})
  add_library(trackline::study ALIAS trackline_study)
  trackline_unity_build(trackline_study)
  # Eigen (header-only, Debian's 3.4): the least-squares solves of the Nomoto identification
  # (study/identification.hpp); private, no trackline header exposes it.
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  # NLopt (Debian's libnlopt-dev, its C interface): the derivative-free searches of `trackline
  # tune` (study/tune.hpp); private, no trackline header exposes it. Linked by name, as the
  # installed trackline-io.pc says (-lnlopt), so that the exported target needs no import of it.
  pkg_check_modules(NLOPT REQUIRED nlopt)
  target_include_directories(trackline_study PRIVATE ${NLOPT_INCLUDE_DIRS})
  target_link_libraries(trackline_study PUBLIC trackline_scenario trackline_output
                        PRIVATE $<BUILD_INTERFACE:trackline_warnings> $<BUILD_INTERFACE:Eigen3::Eigen> nlopt)

  add_library(trackline_io INTERFACE)
  add_library(trackline::io ALIAS trackline_io)
  target_link_libraries(trackline_io INTERFACE trackline_scenario trackline_output trackline_study)

  file(GLOB TRACKLINE_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
  add_executable(trackline_cli ${TRACKLINE_APP_SOURCES})
  trackline_unity_build(trackline_cli)
  set_target_properties(trackline_cli PROPERTIES OUTPUT_NAME trackline TRACKLINE_GLUE ON)
  target_link_libraries(trackline_cli PRIVATE trackline_scenario trackline_output trackline_study CLI11::CLI11
                        trackline_warnings)
  add_executable(trackline::cli ALIAS trackline_cli)
endif()

if(TRACKLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
  # Every example is built and run as a test.
  file(GLOB TRACKLINE_EXAMPLES CONFIGURE_DEPENDS examples/*.cpp)
  foreach(example ${TRACKLINE_EXAMPLES})
    get_filename_component(name ${example} NAME_WE)
    add_executable(example_${name} ${example})
    target_link_libraries(example_${name} PRIVATE trackline trackline_warnings)
    add_test(NAME example.${name} COMMAND example_${name})
    set_tests_properties(example.${name} PROPERTIES ENVIRONMENT TRACKLINE_CHECK_INVARIANTS=1)
  endforeach()
endif()

if(TRACKLINE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- Python module `trackline` (pybind11 + numpy; python/, docs/python.md) ---------------
# Default ON when pybind11 and the Python interpreter and headers are found.
if(TRACKLINE_BUILD_APP)
  # Debian's interpreter, whose python3-numpy and python3-pybind11 these are, rather than
  # whatever python3 comes first on PATH (a pyenv shim has neither); -DPython3_EXECUTABLE=...
  # picks another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(TRACKLINE_PYTHON_DEFAULT ON)
else()
  set(TRACKLINE_PYTHON_DEFAULT OFF)
endif()
option(TRACKLINE_BUILD_PYTHON "Build the Python module trackline (needs pybind11, Python 3 and numpy)"
       ${TRACKLINE_PYTHON_DEFAULT})
if(TRACKLINE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# ---- install / export -----------------------------------------------------------------
# The CMake package (find_package(trackline CONFIG)) exports trackline::trackline, the core,
# and with the io libraries trackline::scenario, trackline::output, trackline::study and
# trackline::io (all three); pkg-config files trackline.pc and trackline-io.pc say the same.
# tests/install/ builds a consumer project against the installed tree.
include(CMakePackageConfigHelpers)
set(TRACKLINE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/trackline)
set(TRACKLINE_EXPORTED trackline)
if(TRACKLINE_BUILD_APP)
  set_target_properties(trackline_geo PROPERTIES EXPORT_NAME geo)
  set_target_properties(trackline_scenario PROPERTIES EXPORT_NAME scenario)
  set_target_properties(trackline_output PROPERTIES EXPORT_NAME output)
  set_target_properties(trackline_study PROPERTIES EXPORT_NAME study)
  set_target_properties(trackline_io PROPERTIES EXPORT_NAME io)
  list(APPEND TRACKLINE_EXPORTED trackline_geo trackline_scenario trackline_output trackline_study trackline_io)
  install(TARGETS trackline_cli)
endif()
install(TARGETS ${TRACKLINE_EXPORTED} EXPORT tracklineTargets)
install(DIRECTORY include/trackline DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${TRACKLINE_GENERATED_INCLUDE}/trackline/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/trackline)
install(EXPORT tracklineTargets NAMESPACE trackline:: DESTINATION ${TRACKLINE_CMAKE_DIR})
set(TRACKLINE_WITH_IO ${TRACKLINE_BUILD_APP})
configure_package_config_file(cmake/tracklineConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tracklineConfig.cmake
  INSTALL_DESTINATION ${TRACKLINE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tracklineConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tracklineConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/tracklineConfigVersion.cmake
  DESTINATION ${TRACKLINE_CMAKE_DIR})
# pkg-config: the prefix is found from the .pc file's own place (${pcfiledir}), so the files
# stay right under `cmake --install --prefix DIR`.
file(RELATIVE_PATH TRACKLINE_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
set(TRACKLINE_PC_FILES trackline)
if(TRACKLINE_BUILD_APP)
  list(APPEND TRACKLINE_PC_FILES trackline-io)
endif()
foreach(pc ${TRACKLINE_PC_FILES})
  configure_file(cmake/${pc}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
