# (In support/, not cli/ itself: tests/CMakeLists.txt includes every cli/*.cmake at configure time.)
# Writes a command's figure scripts without rendering them, renders the named ones to SVG only
# (the PNG pass to /dev/null) and checks their tick labels with tick_labels.py. Invoked by
# figure_layout_tests.cmake as
#   cmake -DEXE=... -DWORK=... -DARGS=a|b -DFIGURES=route|signals -DGNUPLOT=... -DPYTHON=...
#         -DCHECKER=.../tick_labels.py -P tick_label_check.cmake
# ARGS is the command line after the executable, without --out and --no-figures (added here:
# WORK/out); FIGURES the scripts' stems in WORK/out.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${EXE} ${args} --out ${WORK}/out --no-figures WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "trackline ${ARGS} exited ${code}:\n${out}\n${err}")
endif()
string(REPLACE "|" ";" figures "${FIGURES}")
set(svgs)
foreach(f ${figures})
  execute_process(COMMAND ${GNUPLOT} -e "png='/dev/null'; svg='${WORK}/out/${f}.svg'" ${WORK}/out/${f}.gp
                  RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "gnuplot ${f}.gp exited ${code}:\n${err}")
  endif()
  list(APPEND svgs ${WORK}/out/${f}.svg)
endforeach()
execute_process(COMMAND ${PYTHON} ${CHECKER} ${svgs} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "tick labels overlap (tick_labels.py exited ${code})")
endif()
