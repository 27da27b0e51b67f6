# manipopt: manipulability-maximising continuous-time trajectory optimisation on Ceres.
cmake_minimum_required(VERSION 3.16)
project(manipopt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MANIPOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MANIPOPT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MANIPOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MANIPOPT_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(BUILD_SHARED_LIBS "Build libmanipopt as a shared library (OFF: static)" ON)
option(MANIPOPT_WERROR "Treat compiler warnings as errors (CI)" OFF)
# On when Python 3, NumPy and pybind11 are found (python/CMakeLists.txt); never under the
# sanitizers or libFuzzer, whose runtime an uninstrumented interpreter cannot load.
option(MANIPOPT_BUILD_PYTHON "Build the Python package (python/)" ON)

# Every executable lands in <build>/bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Under AddressSanitizer Eigen switches to its own aligned malloc (a header before each block),
# while the uninstrumented libceres uses plain malloc: Eigen memory freed on the other side of
# that boundary (e.g. GradientChecker::ProbeResults) would then be misread. glibc's malloc is
# already 16-byte aligned, which is all Eigen needs here, so keep plain malloc everywhere.
set(MANIPOPT_SANITIZER_EIGEN_FIX -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
if(MANIPOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      ${MANIPOPT_SANITIZER_EIGEN_FIX})
  add_link_options(-fsanitize=address,undefined)
endif()

if(MANIPOPT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MANIPOPT_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  # Coverage instrumentation everywhere; the fuzz targets add the libFuzzer driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      ${MANIPOPT_SANITIZER_EIGEN_FIX})
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(urdfdom REQUIRED)  # its config has no version file
find_package(ccd REQUIRED)
find_package(fcl REQUIRED)
include(cmake/manipoptOmpl.cmake)  # OMPL (RRT-Connect for `initialization: planner`)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)  # collision meshes (STL, OBJ, COLLADA, PLY)
find_package(Qhull REQUIRED)   # convex hulls of meshes (its reentrant C library)
find_package(tinyxml2 REQUIRED)  # package.xml (urdfdom's own XML library)

include(GNUInstallDirs)
set(MANIPOPT_WARNINGS -Wall -Wextra)
if(MANIPOPT_WERROR)
  list(APPEND MANIPOPT_WARNINGS -Werror)
endif()

# Headers are spelled <manipopt/module/name.h> inside the project as outside it: the build tree
# gets an include root whose manipopt/ folder links to the module folders, beside the generated
# umbrella header <manipopt/manipopt.h>; the install tree copies the same layout.
set(MANIPOPT_MODULES core factors kinematics solver)
set(MANIPOPT_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${MANIPOPT_INCLUDE_ROOT}/manipopt)
foreach(module ${MANIPOPT_MODULES})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${module} ${MANIPOPT_INCLUDE_ROOT}/manipopt/${module}
    SYMBOLIC)
endforeach()
configure_file(cmake/manipopt.h.in ${MANIPOPT_INCLUDE_ROOT}/manipopt/manipopt.h @ONLY)

# ---------------------------------------------------------------------------- viewer assets
# viewer.html inlines three.js, pinned by viewer/package.json and its lockfile and installed by
# `npm ci` (scripts/setup.sh), together with the page's own files: all compiled into the library
# (solver/io/viewer_assets.h), so that writing a viewer needs no file at run time. Without the
# npm copy, Debian's libjs-three (r111, which the page also supports) serves.
set(MANIPOPT_THREE_JS "" CACHE FILEPATH
  "three.js ES module inlined into viewer.html (empty: viewer/node_modules, else libjs-three)")
set(MANIPOPT_THREE_NPM ${PROJECT_SOURCE_DIR}/viewer/node_modules/three/build/three.module.min.js)
set(MANIPOPT_THREE_DEBIAN /usr/share/javascript/three/three.module.js)
if(MANIPOPT_THREE_JS)
  set(MANIPOPT_THREE_MODULE ${MANIPOPT_THREE_JS})
elseif(EXISTS ${MANIPOPT_THREE_NPM})
  set(MANIPOPT_THREE_MODULE ${MANIPOPT_THREE_NPM})
elseif(EXISTS ${MANIPOPT_THREE_DEBIAN})
  set(MANIPOPT_THREE_MODULE ${MANIPOPT_THREE_DEBIAN})
  message(STATUS "manipopt: viewer.html inlines Debian's libjs-three (run 'npm ci' in "
    "viewer/ for the pinned three.js)")
else()
  message(FATAL_ERROR "three.js not found for viewer.html: run 'npm ci' in "
    "${PROJECT_SOURCE_DIR}/viewer (scripts/setup.sh does), install libjs-three, or set "
    "MANIPOPT_THREE_JS")
endif()
if(NOT EXISTS ${MANIPOPT_THREE_MODULE})
  message(FATAL_ERROR "MANIPOPT_THREE_JS: no file ${MANIPOPT_THREE_MODULE}")
endif()
set(MANIPOPT_VIEWER_FILES ${PROJECT_SOURCE_DIR}/viewer/viewer.html
  ${PROJECT_SOURCE_DIR}/viewer/viewer.js ${MANIPOPT_THREE_MODULE})
set(MANIPOPT_VIEWER_ASSETS_CC ${PROJECT_BINARY_DIR}/generated/viewer_assets.cc)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${MANIPOPT_VIEWER_ASSETS_CC}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${MANIPOPT_VIEWER_ASSETS_CC}
    "-DASSETS=PageTemplate=${PROJECT_SOURCE_DIR}/viewer/viewer.html|PageScript=${PROJECT_SOURCE_DIR}/viewer/viewer.js|ThreeModule=${MANIPOPT_THREE_MODULE}"
    -P ${PROJECT_SOURCE_DIR}/cmake/EmbedViewerAssets.cmake
  DEPENDS ${MANIPOPT_VIEWER_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedViewerAssets.cmake
  COMMENT "Embedding the viewer's files" VERBATIM)

# ---------------------------------------------------------------------------- library
add_library(manipopt
  core/gp_prior.cc
  core/text_file.cc
  core/trajectory.cc
  core/version.cc
  kinematics/collision_check.cc
  kinematics/body_fit.cc
  kinematics/collision_model.cc
  kinematics/inspection.cc
  kinematics/inverse_kinematics.cc
  kinematics/kinematics.cc
  kinematics/manipulability.cc
  kinematics/max_manipulability.cc
  kinematics/mesh.cc
  kinematics/obstacle_geometry.cc
  kinematics/obstacle_tree.cc
  kinematics/point_cloud.cc
  kinematics/resource_locator.cc
  kinematics/robot_cache.cc
  kinematics/robot_geometry.cc
  kinematics/robot_model.cc
  kinematics/urdf_document.cc
  kinematics/self_collision.cc
  kinematics/srdf.cc
  kinematics/signed_distance.cc
  factors/end_effector_factor.cc
  factors/gp_prior_factor.cc
  factors/kinematics_cache.cc
  factors/limit_factors.cc
  factors/manipulability_factor.cc
  factors/obstacle_factor.cc
  factors/point_factor.cc
  factors/state_prior_factor.cc
  solver/spec/archive.cc
  solver/spec/config_loader.cc
  solver/spec/config_schema.cc
  solver/spec/spec_fields.cc
  solver/gp/initialization.cc
  solver/backend_logging.cc
  solver/helper_thread.cc
  solver/gp_method.cc
  solver/planner.cc
  solver/report.cc
  solver/gp/problem_builder.cc
  solver/spec/problem_spec.cc
  solver/spec/tip_path.cc
  solver/receding_horizon.cc
  solver/result_evaluation.cc
  solver/run_baseline.cc
  solver/gp/sampling_planner.cc
  solver/timing.cc
  solver/baselines/active_set_qp.cc
  solver/baselines/chiaverini_dls.cc
  solver/baselines/controller.cc
  solver/baselines/zhang_qp.cc
  solver/io/file_output.cc
  solver/io/inspection_json.cc
  solver/io/json_writer.cc
  solver/io/output_writers.cc
  solver/io/viewer_writer.cc
  ${MANIPOPT_VIEWER_ASSETS_CC}
)
add_library(manipopt::manipopt ALIAS manipopt)
target_include_directories(manipopt PUBLIC
  $<BUILD_INTERFACE:${MANIPOPT_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Only Eigen is part of the API; the backends stay behind it (an application that builds its
# own Ceres problem from factors/ and solver/gp/problem_builder.h links manipopt::factors).
target_link_libraries(manipopt
  PUBLIC Eigen3::Eigen
  PRIVATE Ceres::ceres urdfdom::urdfdom_model yaml-cpp fcl manipopt::ompl assimp::assimp
    Qhull::qhull_r tinyxml2::tinyxml2)
target_compile_options(manipopt PRIVATE ${MANIPOPT_WARNINGS})
target_compile_definitions(manipopt PRIVATE MANIPOPT_VERSION="${PROJECT_VERSION}")
set_target_properties(manipopt PROPERTIES POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# ---------------------------------------------------------------------------- CLI
# Argument parsing, shared by `manipopt` and `manipopt-bench`.
add_library(manipopt_arguments STATIC solver/cli/arguments.cc)
target_link_libraries(manipopt_arguments PUBLIC manipopt)
target_compile_options(manipopt_arguments PRIVATE ${MANIPOPT_WARNINGS})
set_target_properties(manipopt_arguments PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(manipopt_cli
  solver/cli/main.cc
  solver/cli/inspect_command.cc
  solver/cli/solve_command.cc
  solver/cli/view_command.cc
)
set_target_properties(manipopt_cli PROPERTIES OUTPUT_NAME manipopt
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(manipopt_cli PRIVATE manipopt_arguments)
target_compile_options(manipopt_cli PRIVATE ${MANIPOPT_WARNINGS})

# ---------------------------------------------------------------------------- install, export
# manipopt::factors: the library with Ceres as part of its interface, for applications that
# build their own factor graph from factors/ and solver/gp/problem_builder.h.
add_library(manipopt_factors INTERFACE)
add_library(manipopt::factors ALIAS manipopt_factors)
set_target_properties(manipopt_factors PROPERTIES EXPORT_NAME factors)
target_link_libraries(manipopt_factors INTERFACE manipopt Ceres::ceres)
install(TARGETS manipopt manipopt_cli manipopt_factors EXPORT manipoptTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Only the public headers are installed: those of <manipopt/manipopt.h> and what they include
# (Eigen only), and, for building one's own Ceres graph, the factors and the problem builder
# (manipopt::factors, which links Ceres). The other headers are the library's own.
set(MANIPOPT_PUBLIC_HEADERS
  core/enum_names.h core/error.h core/trajectory.h core/version.h
  kinematics/body_fit.h kinematics/collision_model.h kinematics/inspection.h
  kinematics/inverse_kinematics.h kinematics/kinematics.h kinematics/manipulability.h
  kinematics/mesh.h kinematics/obstacle_geometry.h kinematics/obstacle_tree.h
  kinematics/resource_locator.h kinematics/robot_cache.h kinematics/robot_geometry.h
  kinematics/robot_model.h
  kinematics/signed_distance.h
  solver/backend_logging.h solver/planner.h solver/receding_horizon.h solver/report.h
  solver/result_evaluation.h solver/timing.h
  solver/io/file_output.h solver/io/output_writers.h
  solver/spec/config_loader.h solver/spec/method_options.h solver/spec/problem_spec.h
  solver/spec/requirement.h
  solver/spec/tip_path.h)
set(MANIPOPT_FACTOR_HEADERS
  core/gp_prior.h
  factors/end_effector_factor.h factors/gp_prior_factor.h factors/kinematic_point_factor.h
  factors/kinematics_cache.h factors/limit_factors.h factors/manipulability_factor.h
  factors/obstacle_factor.h factors/point_factor.h factors/state_prior_factor.h
  solver/gp/problem_builder.h)
foreach(header ${MANIPOPT_PUBLIC_HEADERS} ${MANIPOPT_FACTOR_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/manipopt/${folder})
endforeach()
install(FILES ${MANIPOPT_INCLUDE_ROOT}/manipopt/manipopt.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/manipopt)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/manipopt/configs)
set(MANIPOPT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/manipopt)
install(EXPORT manipoptTargets NAMESPACE manipopt:: DESTINATION ${MANIPOPT_CMAKE_DIR})
# The same targets for find_package(manipopt) with -Dmanipopt_DIR=<build folder>.
export(EXPORT manipoptTargets NAMESPACE manipopt::
  FILE ${PROJECT_BINARY_DIR}/manipoptTargets.cmake)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/manipoptConfig.cmake.in
  ${PROJECT_BINARY_DIR}/manipoptConfig.cmake
  INSTALL_DESTINATION ${MANIPOPT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/manipoptConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
configure_file(cmake/manipoptOmpl.cmake ${PROJECT_BINARY_DIR}/manipoptOmpl.cmake COPYONLY)
install(FILES ${PROJECT_BINARY_DIR}/manipoptConfig.cmake
  ${PROJECT_BINARY_DIR}/manipoptConfigVersion.cmake cmake/manipoptOmpl.cmake
  DESTINATION ${MANIPOPT_CMAKE_DIR})

# ---------------------------------------------------------------------------- tests, benchmarks
if(MANIPOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MANIPOPT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MANIPOPT_BUILD_PYTHON AND NOT MANIPOPT_SANITIZE AND NOT MANIPOPT_BUILD_FUZZERS)
  add_subdirectory(python)
endif()
