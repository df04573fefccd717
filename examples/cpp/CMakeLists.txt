# A C++ program built against an installed auvplan with find_package alone (docs/integration.md).
cmake_minimum_required(VERSION 3.25)
project(auvplan_cpp_example LANGUAGES CXX)
find_package(auvplan 0.1 CONFIG REQUIRED)
add_executable(plan_and_certify plan_and_certify.cpp)
target_link_libraries(plan_and_certify PRIVATE auvplan::auvplan)
