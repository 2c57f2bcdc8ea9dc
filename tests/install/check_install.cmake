# Installs the build tree into a scratch prefix and builds tests/install/consumer against it
# as a user would (find_package(trackline CONFIG REQUIRED)), then the core consumer again
# through pkg-config, and checks what both print. Invoked by tests/install/install_tests.cmake:
#   cmake -DBUILD=... -DWORK=... -DCONSUMER=... -DCLI=... -DSCENARIO=... -DVERSION=...
#         -DCXX=... -DCXX_FLAGS=... -DLINKER_FLAGS=... -DBUILD_TYPE=... -P check_install.cmake
cmake_minimum_required(VERSION 3.23)
foreach(required BUILD WORK CONSUMER CLI SCENARIO VERSION CXX BUILD_TYPE)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "check_install.cmake: ${required} is not set")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    list(JOIN ARGN " " line)
    message(FATAL_ERROR "failed (${code}): ${line}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(prefix "${WORK}/prefix")
run(${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")
foreach(installed include/trackline/trackline.hpp include/trackline/version.hpp)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
endforeach()
file(GLOB_RECURSE config "${prefix}/*/tracklineConfig.cmake")
file(GLOB_RECURSE pc_files "${prefix}/*/pkgconfig/trackline.pc")
if(NOT config OR NOT pc_files)
  message(FATAL_ERROR "no tracklineConfig.cmake or trackline.pc under ${prefix}")
endif()

# The consumer project, configured with the build's compiler and flags (a sanitizer build's
# libraries need its runtime), and nothing of the source tree on its paths.
run(${CMAKE_COMMAND} -S "${CONSUMER}" -B "${WORK}/build" "-DCMAKE_PREFIX_PATH=${prefix}"
    "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
run(${CMAKE_COMMAND} --build "${WORK}/build")

run("${WORK}/build/core_consumer")
set(core_output "${run_output}")
if(NOT core_output MATCHES "^version ${VERSION}\nrevision [^\n]+\nitae_we 16\\.82\n$")
  message(FATAL_ERROR "core_consumer printed\n${core_output}\nexpected version ${VERSION} and Table 2's 16.82")
endif()

# io: the installed libraries give the CLI's summary.json byte for byte.
run("${WORK}/build/io_consumer" "${SCENARIO}")
file(WRITE "${WORK}/io_summary.json" "${run_output}")
run("${CLI}" run "${SCENARIO}" --no-figures --out "${WORK}/cli")
run(${CMAKE_COMMAND} -E compare_files "${WORK}/io_summary.json" "${WORK}/cli/summary.json")

# pkg-config: the same core consumer, compiled by hand.
list(GET pc_files 0 pc_file)
get_filename_component(pc_dir "${pc_file}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
find_program(PKG_CONFIG pkg-config REQUIRED)
run(${PKG_CONFIG} --modversion trackline)
string(STRIP "${run_output}" pc_version)
if(NOT pc_version STREQUAL VERSION)
  message(FATAL_ERROR "pkg-config says trackline ${pc_version}, expected ${VERSION}")
endif()
run(${PKG_CONFIG} --cflags --libs trackline)
separate_arguments(pc_flags UNIX_COMMAND "${run_output}")
separate_arguments(extra_flags UNIX_COMMAND "${CXX_FLAGS} ${LINKER_FLAGS}")
run(${CXX} ${extra_flags} "${CONSUMER}/core_consumer.cpp" -o "${WORK}/core_consumer_pc" ${pc_flags})
run("${WORK}/core_consumer_pc")
if(NOT run_output STREQUAL core_output)
  message(FATAL_ERROR "the pkg-config build printed\n${run_output}\nthe CMake build\n${core_output}")
endif()
message(STATUS "installed package: find_package and pkg-config consumers agree (${VERSION})")
