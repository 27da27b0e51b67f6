# `cmake --install` into a scratch prefix, then Python imports manipopt from there (not from the
# build tree) and plans the Fig. 3 scenario with the installed extension and library.
# Inputs: BUILD_DIR, WORK_DIR, PYTHON, PACKAGE_DIR (relative to the prefix), SCENARIO.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}
  OUTPUT_QUIET RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${result})")
endif()
set(check "import manipopt, sys
assert manipopt.__file__.startswith(sys.argv[1]), manipopt.__file__
r = manipopt.plan(manipopt.Problem.from_yaml(sys.argv[2]))
assert r.ok, r.status
print('installed package at', manipopt.__file__, 'plans:', r)")
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK_DIR}/${PACKAGE_DIR}
  ${PYTHON} -c "${check}" ${WORK_DIR} ${SCENARIO} WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the installed package does not import and plan (${result})")
endif()
