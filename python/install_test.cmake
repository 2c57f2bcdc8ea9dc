# ctest python.install: installs the Python component into a fresh prefix and imports the
# package from there (not from the build tree), as a user of `cmake --install` would.
# Variables: BUILD (the build tree), PREFIX (a scratch prefix), SITE (the package directory
# relative to the prefix), PYTHON (the interpreter), SCENARIO (a scenario file to run).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} --component python
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed (${rc})")
endif()
foreach(file __init__.py py.typed _trackline.pyi)
  if(NOT EXISTS ${PREFIX}/${SITE}/trackline/${file})
    message(FATAL_ERROR "not installed: ${PREFIX}/${SITE}/trackline/${file}")
  endif()
endforeach()
set(check [=[
import sys, trackline
prefix = sys.argv[1]
assert trackline.__file__.startswith(prefix), trackline.__file__
assert trackline._trackline.__file__.startswith(prefix), trackline._trackline.__file__
r = trackline.simulate(trackline.Scenario.from_file(sys.argv[2]).with_overrides({"simulation.duration": 10}))
assert r.trajectory["t_s"][-1] == 10.0 and r.metrics["steps"] == 1000, r.metrics
print("imported", trackline.__version__, "from", trackline.__file__)
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONHOME PYTHONPATH=${PREFIX}/${SITE}
                        ${PYTHON} -c "${check}" ${PREFIX} ${SCENARIO}
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "importing the installed package failed (${rc})")
endif()
