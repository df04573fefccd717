cmake_minimum_required(VERSION 3.25)
project(auvplan_consumer LANGUAGES C CXX)
find_package(auvplan 0.1 CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE auvplan::auvplan)
# The C API used from C99 (tests/c_api/c_api_test.c). The static library needs the C++ runtime,
# so the executable is linked by the C++ driver.
add_executable(c_api_consumer ${CMAKE_CURRENT_SOURCE_DIR}/../c_api/c_api_test.c)
set_target_properties(c_api_consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                LINKER_LANGUAGE CXX)
target_compile_options(c_api_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(c_api_consumer PRIVATE auvplan::auvplan m)
