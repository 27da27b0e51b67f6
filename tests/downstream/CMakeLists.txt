# A project that uses manipopt the way an outside user would: find_package against an install
# or a build tree, building the umbrella-header smoke program, a factor graph of its own
# (manipopt::factors) and every docs/examples program.
cmake_minimum_required(VERSION 3.16)
project(manipopt_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(manipopt 0.1 REQUIRED COMPONENTS factors)
add_executable(umbrella_only umbrella_only.cc)
target_link_libraries(umbrella_only PRIVATE manipopt::manipopt)
# One's own graph from the factors: manipopt::factors brings Ceres.
add_executable(own_graph own_graph.cc)
target_link_libraries(own_graph PRIVATE manipopt::factors)
foreach(example plan_in_code replan_warm inspect_kinematics)
  add_subdirectory(${MANIPOPT_EXAMPLES_DIR}/${example} ${example})
endforeach()
