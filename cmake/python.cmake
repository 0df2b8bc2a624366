# SKYHERD_PYTHON: the Python package skyherd (python/: the extension
# skyherd._core) and the bridge that lets `skyherd run` embed Python for
# navigator.type python. On by default when pybind11 (pybind11-dev), the
# Python headers (python3-dev) and an interpreter that imports numpy are found.
#
# The interpreter: Python3_EXECUTABLE when given, else the first of
# `python3` on PATH and /usr/bin/python3 whose `import numpy` works (a
# separately installed python3 without numpy may come first on PATH).
if(NOT Python3_EXECUTABLE)
  find_program(SKYHERD_PATH_PYTHON3 python3)
  foreach(candidate ${SKYHERD_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE numpy_rc
        OUTPUT_QUIET ERROR_QUIET)
      if(numpy_rc EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python of the skyherd package (imports numpy)")
        break()
      endif()
    endif()
  endforeach()
endif()
set(skyherd_python_default OFF)
if(Python3_EXECUTABLE)
  find_package(Python3 3.8 COMPONENTS Interpreter Development QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
    if(pybind11_FOUND)
      set(skyherd_python_default ON)
    endif()
  endif()
endif()
# A tree first configured before the packages were installed turns the
# package on once they are (scripts/test.sh installs them, then rebuilds);
# -DSKYHERD_PYTHON=OFF given at the first configure stays off.
if(NOT DEFINED CACHE{SKYHERD_PYTHON})
  set(SKYHERD_PYTHON_AUTO ON CACHE INTERNAL "SKYHERD_PYTHON follows what is found")
elseif(SKYHERD_PYTHON_AUTO AND NOT SKYHERD_PYTHON AND skyherd_python_default)
  set(SKYHERD_PYTHON ON CACHE BOOL "Build the Python package and the python navigator's bridge" FORCE)
endif()
option(SKYHERD_PYTHON "Build the Python package and the python navigator's bridge" ${skyherd_python_default})
if(SKYHERD_PYTHON)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "SKYHERD_PYTHON needs pybind11-dev, python3-dev and a python3 that imports numpy "
                        "(python3-numpy); set Python3_EXECUTABLE to choose the interpreter")
  endif()
  message(STATUS "skyherd Python package: ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
else()
  message(STATUS "skyherd Python package: off (needs pybind11-dev, python3-dev, python3-numpy)")
endif()
