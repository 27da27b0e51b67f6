# Google Benchmark micro-benchmarks (and, later, the Table I harness).
find_package(benchmark REQUIRED)

add_executable(manipopt_bench_kinematics bench_kinematics.cc)
target_link_libraries(manipopt_bench_kinematics PRIVATE manipopt benchmark::benchmark)
target_compile_definitions(manipopt_bench_kinematics PRIVATE
  MANIPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(manipopt_bench_kinematics PRIVATE ${MANIPOPT_WARNINGS})

add_executable(manipopt_bench_planner bench_planner.cc)
target_link_libraries(manipopt_bench_planner PRIVATE manipopt benchmark::benchmark)
target_compile_definitions(manipopt_bench_planner PRIVATE
  MANIPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(manipopt_bench_planner PRIVATE ${MANIPOPT_WARNINGS})
