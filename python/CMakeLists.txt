# The Python package `trackline` (docs/python.md): the extension trackline/_trackline (this
# folder's src/), the pure-Python layer trackline/__init__.py and the type stubs, generated
# from the field tables after each build by generate_stubs.py.
#
# Build tree: ${CMAKE_BINARY_DIR}/python/trackline/ is the package, so
#   PYTHONPATH=build/python /usr/bin/python3 -c 'import trackline'
# works without installing. `cmake --install build --component python` installs the package into
# TRACKLINE_PYTHON_INSTALL_DIR under the install prefix.
if(NOT TRACKLINE_BUILD_APP)
  message(FATAL_ERROR "TRACKLINE_BUILD_PYTHON needs TRACKLINE_BUILD_APP (the scenario reader and the io libraries)")
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "TRACKLINE_BUILD_PYTHON needs Python 3 (interpreter and headers) and pybind11 "
                      "(Debian: python3-dev pybind11-dev python3-numpy)")
endif()

set(TRACKLINE_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/trackline)

# NO_EXTRAS: no link-time optimisation or stripping, so the module runs exactly the code the
# CLI runs (the results are compared bit for bit by tests/python).
pybind11_add_module(trackline_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(trackline_python PROPERTIES
  OUTPUT_NAME _trackline
  LIBRARY_OUTPUT_DIRECTORY ${TRACKLINE_PYTHON_PACKAGE_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(trackline_python PRIVATE trackline_scenario trackline_output trackline_study trackline_warnings)

# The pure-Python files, copied into the build tree's package (re-copied when they change).
set(TRACKLINE_PYTHON_FILES __init__.py py.typed)
foreach(file ${TRACKLINE_PYTHON_FILES})
  configure_file(trackline/${file} ${TRACKLINE_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# The stubs, generated from the module just built (its classes come from the field tables).
add_custom_command(TARGET trackline_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/generate_stubs.py ${TRACKLINE_PYTHON_PACKAGE_DIR}/_trackline.pyi
  COMMENT "Generating the type stubs trackline/_trackline.pyi from the field tables"
  VERBATIM)

# ---- install ---------------------------------------------------------------------------------
# Default: the interpreter's own platlib (sysconfig's default scheme) relative to the install
# prefix when it lies below it (Debian: lib/python3.11/dist-packages under /usr/local), else
# the posix_prefix scheme's (lib/python3.11/site-packages).
if(NOT DEFINED TRACKLINE_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
            "import sysconfig; print(sysconfig.get_path('platlib')); print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '@', 'base': '@'})[2:])"
    OUTPUT_VARIABLE python_paths OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" python_paths "${python_paths}")
  list(GET python_paths 0 platlib)
  list(GET python_paths 1 prefix_relative)
  string(FIND "${platlib}" "${CMAKE_INSTALL_PREFIX}/" below)
  if(below EQUAL 0)
    file(RELATIVE_PATH prefix_relative ${CMAKE_INSTALL_PREFIX} ${platlib})
  endif()
  set(TRACKLINE_PYTHON_INSTALL_DIR ${prefix_relative} CACHE STRING
      "Where `cmake --install` puts the Python package trackline, relative to the install prefix")
endif()
install(TARGETS trackline_python LIBRARY DESTINATION ${TRACKLINE_PYTHON_INSTALL_DIR}/trackline COMPONENT python)
install(FILES ${TRACKLINE_PYTHON_PACKAGE_DIR}/__init__.py ${TRACKLINE_PYTHON_PACKAGE_DIR}/py.typed
              ${TRACKLINE_PYTHON_PACKAGE_DIR}/_trackline.pyi
        DESTINATION ${TRACKLINE_PYTHON_INSTALL_DIR}/trackline COMPONENT python)

# ---- tests -------------------------------------------------------------------------------------
if(TRACKLINE_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.pytest PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TRACKLINE_CLI=$<TARGET_FILE:trackline_cli>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 300)
  add_test(NAME python.install
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/python-install-test
                   -DSITE=${TRACKLINE_PYTHON_INSTALL_DIR} -DPYTHON=${Python3_EXECUTABLE}
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/paper-case1.yaml
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  # Both this and install.consumer run `cmake --install` on the build tree, which writes its
  # install_manifest.txt: never at the same time.
  set_tests_properties(python.install PROPERTIES LABELS python RESOURCE_LOCK trackline_build_install)
endif()
