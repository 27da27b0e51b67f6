# Google Benchmark micro-benchmarks and the Table I harness.
find_package(benchmark REQUIRED)

add_executable(manipopt_bench_kinematics bench_kinematics.cc)
target_link_libraries(manipopt_bench_kinematics PRIVATE manipopt benchmark::benchmark)
target_compile_definitions(manipopt_bench_kinematics PRIVATE
  MANIPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(manipopt_bench_kinematics PRIVATE ${MANIPOPT_WARNINGS})

add_executable(manipopt_bench_planner bench_planner.cc)
target_link_libraries(manipopt_bench_planner PRIVATE manipopt Ceres::ceres benchmark::benchmark)
target_compile_definitions(manipopt_bench_planner PRIVATE
  MANIPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(manipopt_bench_planner PRIVATE ${MANIPOPT_WARNINGS})

# The Table I / Fig. 5 harness: a small library (tested in tests/bench) and manipopt-bench.
add_library(manipopt_harness STATIC
  harness/harness.cc
  harness/clutter.cc
  harness/bar_chart.cc)
find_package(Threads REQUIRED)  # --jobs
target_link_libraries(manipopt_harness PUBLIC manipopt manipopt_arguments Threads::Threads)
target_include_directories(manipopt_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(manipopt_harness PRIVATE MANIPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(manipopt_harness PRIVATE ${MANIPOPT_WARNINGS})

add_executable(manipopt_bench_harness harness/main.cc)
set_target_properties(manipopt_bench_harness PROPERTIES OUTPUT_NAME manipopt-bench)
target_link_libraries(manipopt_bench_harness PRIVATE manipopt_harness)
target_compile_options(manipopt_bench_harness PRIVATE ${MANIPOPT_WARNINGS})
