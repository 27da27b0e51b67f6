# A project that uses manipopt the way an outside user would: find_package against an install.
cmake_minimum_required(VERSION 3.16)
project(manipopt_downstream LANGUAGES CXX)
find_package(manipopt REQUIRED)
add_executable(downstream main.cc)
target_link_libraries(downstream PRIVATE manipopt::manipopt)
