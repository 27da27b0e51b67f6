# GoogleTest suite, mirroring the module folders.
find_package(GTest REQUIRED)
include(GoogleTest)

# Each build tree gets its own scratch folder (gtest's TempDir() reads TEST_TMPDIR), so that two
# builds' suites running at once on one machine do not share files.
set(MANIPOPT_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${MANIPOPT_TEST_TMPDIR})
set(MANIPOPT_TEST_ENV PROPERTIES ENVIRONMENT TEST_TMPDIR=${MANIPOPT_TEST_TMPDIR})

function(manipopt_test name)
  add_executable(${name} ${ARGN})
  # Tests reach below the API (factors, the builder), so they link the backends too.
  target_link_libraries(${name} PRIVATE manipopt Ceres::ceres GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE MANIPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE ${MANIPOPT_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${MANIPOPT_TEST_ENV})
endfunction()

manipopt_test(kinematics_test
  kinematics/robot_model_test.cc
  kinematics/kinematics_test.cc
  kinematics/manipulability_test.cc
  kinematics/signed_distance_test.cc
  kinematics/inverse_kinematics_test.cc
  kinematics/obstacle_tree_test.cc
  kinematics/max_manipulability_test.cc
  kinematics/mesh_test.cc
  kinematics/point_cloud_test.cc
  kinematics/resource_locator_test.cc
  kinematics/srdf_test.cc
  kinematics/robot_cache_test.cc
  kinematics/body_fit_test.cc
  kinematics/obstacle_geometry_test.cc
  kinematics/self_collision_test.cc)
manipopt_test(core_test
  core/gp_prior_test.cc)
manipopt_test(factors_test
  factors/gp_prior_factor_test.cc
  factors/state_prior_factor_test.cc
  factors/manipulability_factor_test.cc
  factors/end_effector_factor_test.cc
  factors/limit_factors_test.cc
  factors/obstacle_factor_test.cc
  factors/factor_contract_test.cc)
manipopt_test(solver_test
  solver/io/json_writer_test.cc
  solver/config_loader_test.cc
  solver/planner_test.cc
  solver/acceleration_limits_test.cc
  solver/pose_goal_test.cc
  solver/waypoints_test.cc
  solver/tip_path_test.cc
  solver/collision_planner_test.cc
  solver/reaching_test.cc
  solver/chiaverini_dls_test.cc
  solver/active_set_qp_test.cc
  solver/zhang_qp_test.cc
  solver/safety_test.cc
  solver/problem_builder_test.cc
  solver/receding_horizon_test.cc
  solver/helper_thread_test.cc
  solver/io/output_writers_test.cc
  solver/io/viewer_writer_test.cc
  solver/config_schema_test.cc)
target_link_libraries(solver_test PRIVATE yaml-cpp)  # reads the JSON outputs back

# The kinematics and factor hot paths compiled with Eigen's allocation guard: any heap
# allocation while a test has switched it off aborts.
add_executable(no_allocation_test kinematics/no_allocation_test.cc
  factors/no_allocation_factors_test.cc
  ${PROJECT_SOURCE_DIR}/core/gp_prior.cc
  ${PROJECT_SOURCE_DIR}/core/text_file.cc
  ${PROJECT_SOURCE_DIR}/kinematics/robot_model.cc
  ${PROJECT_SOURCE_DIR}/kinematics/robot_geometry.cc
  ${PROJECT_SOURCE_DIR}/kinematics/urdf_document.cc
  ${PROJECT_SOURCE_DIR}/kinematics/resource_locator.cc
  ${PROJECT_SOURCE_DIR}/kinematics/mesh.cc
  ${PROJECT_SOURCE_DIR}/kinematics/point_cloud.cc
  ${PROJECT_SOURCE_DIR}/kinematics/body_fit.cc
  ${PROJECT_SOURCE_DIR}/kinematics/signed_distance.cc
  ${PROJECT_SOURCE_DIR}/kinematics/kinematics.cc
  ${PROJECT_SOURCE_DIR}/kinematics/manipulability.cc
  ${PROJECT_SOURCE_DIR}/kinematics/collision_model.cc
  ${PROJECT_SOURCE_DIR}/kinematics/self_collision.cc
  ${PROJECT_SOURCE_DIR}/kinematics/obstacle_tree.cc
  ${PROJECT_SOURCE_DIR}/factors/kinematics_cache.cc
  ${PROJECT_SOURCE_DIR}/factors/point_factor.cc
  ${PROJECT_SOURCE_DIR}/factors/gp_prior_factor.cc
  ${PROJECT_SOURCE_DIR}/factors/state_prior_factor.cc
  ${PROJECT_SOURCE_DIR}/factors/manipulability_factor.cc
  ${PROJECT_SOURCE_DIR}/factors/limit_factors.cc
  ${PROJECT_SOURCE_DIR}/factors/end_effector_factor.cc
  ${PROJECT_SOURCE_DIR}/factors/obstacle_factor.cc)
target_compile_definitions(no_allocation_test PRIVATE EIGEN_RUNTIME_NO_MALLOC
  MANIPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(no_allocation_test PRIVATE ${MANIPOPT_INCLUDE_ROOT} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(no_allocation_test PRIVATE Eigen3::Eigen Ceres::ceres urdfdom::urdfdom_model fcl
  tinyxml2::tinyxml2
  assimp::assimp Qhull::qhull_r GTest::gtest_main)
gtest_discover_tests(no_allocation_test DISCOVERY_TIMEOUT 60 ${MANIPOPT_TEST_ENV})

# The CLI, run as a user would: exit codes, stderr and output formats.
manipopt_test(cli_test cli/inspect_cli_test.cc cli/solve_cli_test.cc cli/safety_cli_test.cc
  cli/robot_description_cli_test.cc)
target_link_libraries(cli_test PRIVATE yaml-cpp)  # reads the JSON outputs back
target_compile_definitions(cli_test PRIVATE MANIPOPT_CLI="$<TARGET_FILE:manipopt_cli>"
  MANIPOPT_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test manipopt_cli)

# Downstream projects built against the install tree and the build tree with
# find_package(manipopt): the umbrella header and docs/examples (tests/downstream).
if(MANIPOPT_SANITIZE)
  set(MANIPOPT_DOWNSTREAM_FLAGS "-fsanitize=address,undefined ${MANIPOPT_SANITIZER_EIGEN_FIX}")
endif()
get_target_property(MANIPOPT_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME downstream_find_package
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream -DCXX=${CMAKE_CXX_COMPILER}
    -DEIGEN_INCLUDE=${MANIPOPT_EIGEN_INCLUDE} -DFLAGS=${MANIPOPT_DOWNSTREAM_FLAGS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream_test.cmake)
set_tests_properties(downstream_find_package PROPERTIES TIMEOUT 900 LABELS downstream)

# Fuzzing: the regression test replays the seed corpus and saved crash inputs in every build;
# the libFuzzer targets themselves need clang (MANIPOPT_BUILD_FUZZERS, run by .ci/run).
manipopt_test(fuzz_regression_test fuzz/fuzz_regression_test.cc)
if(MANIPOPT_BUILD_FUZZERS)
  foreach(target fuzz_config_loader fuzz_urdf fuzz_geometry_files)
    add_executable(${target} fuzz/${target}.cc)
    target_link_libraries(${target} PRIVATE manipopt Ceres::ceres)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE MANIPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The Table I harness (bench/harness), when the benchmarks are built.
if(MANIPOPT_BUILD_BENCHMARKS)
  manipopt_test(harness_test bench/harness_test.cc)
  target_link_libraries(harness_test PRIVATE manipopt_harness)
  target_compile_definitions(harness_test PRIVATE MANIPOPT_BENCH="$<TARGET_FILE:manipopt_bench_harness>")
  add_dependencies(harness_test manipopt_bench_harness)
endif()

# The viewer in headless Chromium (tests/viewer/browser_test.py): Fig. 4's page at t = 0, 3 s
# and mid-time; the screenshot at 3 s is kept in <build>/artifacts/ for review. The same page
# again on Debian's libjs-three, the fallback three.js. Without Chromium or libjs-three the tests
# are there and fail, saying so (scripts/setup.sh --tests installs both).
find_program(MANIPOPT_CHROMIUM NAMES chromium chromium-browser google-chrome)
find_program(MANIPOPT_PYTHON3 NAMES python3)
set(MANIPOPT_BROWSER_TEST ${MANIPOPT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.py
  --manipopt $<TARGET_FILE:manipopt_cli> --chromium ${MANIPOPT_CHROMIUM}
  --config ${PROJECT_SOURCE_DIR}/configs/scenarios/fig4_table_obstacle.yaml)
if(MANIPOPT_CHROMIUM AND MANIPOPT_PYTHON3)
  add_test(NAME viewer_browser COMMAND ${MANIPOPT_BROWSER_TEST}
    --out ${CMAKE_CURRENT_BINARY_DIR}/viewer_fig4
    --artifact ${PROJECT_BINARY_DIR}/artifacts/fig4_viewer.png)
else()
  add_test(NAME viewer_browser COMMAND ${CMAKE_COMMAND} -E echo
    "viewer test not run: needs chromium and python3 (scripts/setup.sh --tests)")
  set_tests_properties(viewer_browser PROPERTIES WILL_FAIL ON)
endif()
if(MANIPOPT_CHROMIUM AND MANIPOPT_PYTHON3 AND EXISTS ${MANIPOPT_THREE_DEBIAN})
  add_test(NAME viewer_browser_debian_three COMMAND ${MANIPOPT_BROWSER_TEST}
    --out ${CMAKE_CURRENT_BINARY_DIR}/viewer_fig4_debian_three --three ${MANIPOPT_THREE_DEBIAN})
else()
  add_test(NAME viewer_browser_debian_three COMMAND ${CMAKE_COMMAND} -E echo
    "viewer test on libjs-three not run: needs chromium, python3 and libjs-three")
  set_tests_properties(viewer_browser_debian_three PROPERTIES WILL_FAIL ON)
endif()
set_tests_properties(viewer_browser viewer_browser_debian_three PROPERTIES TIMEOUT 600
  LABELS viewer)
