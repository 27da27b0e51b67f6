# The Python package: the extension manipopt._manipopt (pybind11) plus the pure-Python modules
# of python/manipopt/, assembled in <build>/python/manipopt/ so that PYTHONPATH=<build>/python
# imports it, and installed into MANIPOPT_PYTHON_INSTALL_DIR.

# Debian's interpreter by default: it is the one that has Debian's NumPy and pybind11 (a pyenv or
# conda python3 earlier on PATH would not). -DPython_EXECUTABLE=... picks another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy"
    RESULT_VARIABLE MANIPOPT_NUMPY_MISSING OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND OR MANIPOPT_NUMPY_MISSING)
  set(why "needs Python 3 with NumPy and pybind11: python3-dev python3-numpy pybind11-dev")
  message(STATUS "manipopt: Python package not built (${why}; -DMANIPOPT_BUILD_PYTHON=OFF to "
    "build without it)")
  if(MANIPOPT_BUILD_TESTS)
    # Not silently skipped: the suite fails until the package builds or is switched off.
    add_test(NAME python_tests COMMAND ${CMAKE_COMMAND} -E echo "Python package not built: ${why}")
    set_tests_properties(python_tests PROPERTIES WILL_FAIL ON LABELS python)
  endif()
  return()
endif()
if(NOT TARGET manipopt_harness)
  message(STATUS "manipopt: Python package not built (it needs MANIPOPT_BUILD_BENCHMARKS)")
  return()
endif()

set(MANIPOPT_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/manipopt)
set(MANIPOPT_PYTHON_INSTALL_DIR
  lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages CACHE STRING
  "Where cmake --install puts the manipopt package, relative to the prefix (or absolute)")

# NO_EXTRAS: no link-time optimisation (a serial LTO link costs more than it gains here).
pybind11_add_module(manipopt_python MODULE NO_EXTRAS
  src/module.cc
  src/arrays.cc
  src/robot_bindings.cc
  src/planning_bindings.cc
  src/bench_bindings.cc)
set_target_properties(manipopt_harness PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(manipopt_python PRIVATE manipopt manipopt_harness yaml-cpp)
target_compile_options(manipopt_python PRIVATE ${MANIPOPT_WARNINGS})
# The installed extension finds libmanipopt in the prefix's library folder.
if(IS_ABSOLUTE ${MANIPOPT_PYTHON_INSTALL_DIR})
  set(python_package_dir ${MANIPOPT_PYTHON_INSTALL_DIR}/manipopt)
else()
  set(python_package_dir ${CMAKE_INSTALL_PREFIX}/${MANIPOPT_PYTHON_INSTALL_DIR}/manipopt)
endif()
file(RELATIVE_PATH python_to_lib ${python_package_dir}
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(manipopt_python PROPERTIES
  OUTPUT_NAME _manipopt
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${MANIPOPT_PYTHON_DIR}
  INSTALL_RPATH "$ORIGIN/${python_to_lib}")

# The pure-Python modules and stubs, copied beside the extension (and configured: __version__).
file(GLOB MANIPOPT_PYTHON_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/manipopt/*.py ${CMAKE_CURRENT_SOURCE_DIR}/manipopt/*.pyi
  ${CMAKE_CURRENT_SOURCE_DIR}/manipopt/py.typed)
set(MANIPOPT_PYTHON_COPIES "")
foreach(source ${MANIPOPT_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${MANIPOPT_PYTHON_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${source} ${MANIPOPT_PYTHON_DIR}/${name}
    DEPENDS ${source})
  list(APPEND MANIPOPT_PYTHON_COPIES ${MANIPOPT_PYTHON_DIR}/${name})
endforeach()
configure_file(manipopt/_version.py.in ${MANIPOPT_PYTHON_DIR}/_version.py @ONLY)
add_custom_target(manipopt_python_package ALL DEPENDS ${MANIPOPT_PYTHON_COPIES})
add_dependencies(manipopt_python manipopt_python_package)

install(TARGETS manipopt_python LIBRARY DESTINATION ${MANIPOPT_PYTHON_INSTALL_DIR}/manipopt)
install(FILES ${MANIPOPT_PYTHON_COPIES} ${MANIPOPT_PYTHON_DIR}/_version.py
  DESTINATION ${MANIPOPT_PYTHON_INSTALL_DIR}/manipopt)

if(MANIPOPT_BUILD_TESTS)
  # pytest beside the C++ tests; a run that collects nothing fails (pytest exits 5).
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 900 LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MANIPOPT_CLI=$<TARGET_FILE:manipopt_cli>;MANIPOPT_BENCH=$<TARGET_FILE:manipopt_bench_harness>;MANIPOPT_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endif()
if(MANIPOPT_BUILD_TESTS AND NOT IS_ABSOLUTE ${MANIPOPT_PYTHON_INSTALL_DIR})
  add_test(NAME python_install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DPYTHON=${Python_EXECUTABLE}
      -DPACKAGE_DIR=${MANIPOPT_PYTHON_INSTALL_DIR}
      -DSCENARIO=${PROJECT_SOURCE_DIR}/configs/scenarios/fig3_goal_config.yaml
      -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_install_test.cmake)
  set_tests_properties(python_install PROPERTIES TIMEOUT 300 LABELS python)
endif()
