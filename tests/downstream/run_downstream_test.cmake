# The package as a downstream project sees it. Installs the built project into a scratch
# prefix, then, against the install tree and against the build tree (-Dmanipopt_DIR), builds
# tests/downstream (the umbrella header, a factor graph of its own and every docs/examples
# program) and runs the programs. Checks that only the public headers are installed, that
# <manipopt/manipopt.h> pulls in no backend header and that no exported CMake file names a
# dependency's library by absolute path.
# Inputs: SOURCE_DIR, BUILD_DIR, WORK_DIR, CXX, EIGEN_INCLUDE, FLAGS (compile and link flags).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/install)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/include/manipopt/manipopt.h)
  message(FATAL_ERROR "the install tree has no include/manipopt/manipopt.h")
endif()
# Only the public headers are installed (CMakeLists.txt, MANIPOPT_PUBLIC_HEADERS and
# MANIPOPT_FACTOR_HEADERS): not the library's own.
foreach(internal solver/spec/config_schema.h solver/spec/archive.h solver/io/viewer_assets.h
                 solver/gp/initialization.h kinematics/urdf_document.h solver/cli/commands.h)
  if(EXISTS ${prefix}/include/manipopt/${internal})
    message(FATAL_ERROR "the install tree holds the internal header ${internal}")
  endif()
endforeach()
file(GLOB libraries ${prefix}/lib*/libmanipopt.*)
message(STATUS "installed: ${libraries}")

# Exported CMake files: any library path in them is manipopt's own.
file(GLOB_RECURSE exported ${prefix}/*.cmake)
list(APPEND exported ${BUILD_DIR}/manipoptTargets.cmake ${BUILD_DIR}/manipoptConfig.cmake)
foreach(file ${exported})
  file(READ ${file} text)
  string(REGEX MATCHALL "[^ \t\n\";]*\\.(so|a)(\\.[0-9.]+)?[\" \n]" paths "${text}")
  foreach(path ${paths})
    if(NOT path MATCHES "libmanipopt")
      message(FATAL_ERROR "${file} names a dependency's library by path: ${path}")
    endif()
  endforeach()
endforeach()

# The umbrella header's includes, as the preprocessor follows them.
foreach(include_root ${prefix}/include ${BUILD_DIR}/include)
  execute_process(COMMAND ${CXX} -std=c++17 -M -I${include_root} -isystem ${EIGEN_INCLUDE}
                          ${SOURCE_DIR}/tests/downstream/umbrella_only.cc
                  OUTPUT_VARIABLE dependencies RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "cannot preprocess umbrella_only.cc against ${include_root}")
  endif()
  string(REGEX MATCH "[^ ]*(ceres|fcl|ompl|yaml-cpp|urdf|glog|boost)/[^ ]*" backend "${dependencies}")
  if(backend)
    message(FATAL_ERROR "<manipopt/manipopt.h> (${include_root}) includes ${backend}")
  endif()
endforeach()

set(urdf ${prefix}/share/manipopt/configs/robots/ur10.urdf)
set(scenario ${prefix}/share/manipopt/configs/scenarios/fig3_goal_config.yaml)
foreach(tree install build)
  if(tree STREQUAL install)
    set(find -DCMAKE_PREFIX_PATH=${prefix})
  else()
    set(find -Dmanipopt_DIR=${BUILD_DIR})
  endif()
  set(out ${WORK_DIR}/against_${tree}_tree)
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/downstream -B ${out} ${find}
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX}
      -DMANIPOPT_EXAMPLES_DIR=${SOURCE_DIR}/docs/examples
      "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
  run(${CMAKE_COMMAND} --build ${out} -j2)
  run(${out}/umbrella_only ${urdf})
  run(${out}/own_graph)
  run(${out}/plan_in_code/plan_in_code ${urdf})
  run(${out}/replan_warm/replan_warm ${scenario})
  run(${out}/inspect_kinematics/inspect_kinematics ${urdf})
endforeach()
