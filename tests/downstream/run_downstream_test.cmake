# Installs the already built project into a scratch prefix, then configures, builds and runs
# tests/downstream against it with find_package(manipopt).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/install)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/downstream -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    -DMANIPOPT_EXAMPLES_DIR=${SOURCE_DIR}/docs/examples)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
run(${WORK_DIR}/build/downstream ${prefix}/share/manipopt/configs/robots/ur10.urdf)
run(${WORK_DIR}/build/plan_in_code ${prefix}/share/manipopt/configs/robots/ur10.urdf)
