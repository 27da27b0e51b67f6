# A project that uses manipopt the way an outside user would: find_package against an install,
# building the smoke program and the documented library example.
cmake_minimum_required(VERSION 3.16)
project(manipopt_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(manipopt REQUIRED)
add_executable(downstream main.cc)
target_link_libraries(downstream PRIVATE manipopt::manipopt)
add_executable(plan_in_code ${MANIPOPT_EXAMPLES_DIR}/plan_in_code.cc)
target_link_libraries(plan_in_code PRIVATE manipopt::manipopt)
