# A program that embeds manipopt: copy this folder, then
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<manipopt install prefix>   (or -Dmanipopt_DIR=<manipopt build folder>)
#   cmake --build build
cmake_minimum_required(VERSION 3.16)
project(plan_in_code LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(manipopt 0.1 REQUIRED)
add_executable(plan_in_code plan_in_code.cc)
target_link_libraries(plan_in_code PRIVATE manipopt::manipopt)
