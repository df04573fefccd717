# Installs the build tree into WORK_DIR/prefix, then builds and runs, against it alone: the consumer
# project (find_package), the C example with pkg-config and a C99 compiler in its strictest mode,
# and the C++ example with find_package (examples/, docs/integration.md).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install into ${WORK_DIR}/prefix failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK_DIR}/build -G ${CMAKE_GENERATOR}
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer against the installed auvplan failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer program failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/c_api_consumer RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the C API consumer program failed: ${rc}")
endif()

# examples/c: cc -std=c99 -Wall -Wextra -pedantic -Werror $(pkg-config --cflags --libs auvplan).
if(EXISTS ${WORK_DIR}/prefix/lib/pkgconfig/auvplan.pc)
  set(ENV{PKG_CONFIG_PATH} ${WORK_DIR}/prefix/lib/pkgconfig)
  execute_process(COMMAND pkg-config --cflags --libs auvplan OUTPUT_VARIABLE flags RESULT_VARIABLE rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config --cflags --libs auvplan failed: ${rc}")
  endif()
  separate_arguments(flags UNIX_COMMAND "${flags}")
  foreach(example certify_route)
    execute_process(COMMAND cc -std=c99 -Wall -Wextra -pedantic -Werror ${EXAMPLES_DIR}/c/${example}.c ${flags}
                            -o ${WORK_DIR}/${example} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "building examples/c/${example}.c with pkg-config failed: ${rc}")
    endif()
    execute_process(COMMAND ${WORK_DIR}/${example} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
    message(STATUS "${example}:\n${out}")
    if(NOT rc EQUAL 0 OR NOT out MATCHES "auvplan [0-9]+\\.[0-9]+\\.[0-9]+" OR NOT out MATCHES "proven")
      message(FATAL_ERROR "examples/c/${example} failed (${rc}) or did not print the version and a proven verdict")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "no auvplan.pc in ${WORK_DIR}/prefix/lib/pkgconfig: was the shared library built (AUVPLAN_BUILD_SHARED)?")
endif()

# examples/cpp: find_package(auvplan) alone.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${EXAMPLES_DIR}/cpp -B ${WORK_DIR}/build-cpp -G ${CMAKE_GENERATOR}
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring examples/cpp against the installed auvplan failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build-cpp RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building examples/cpp failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build-cpp/plan_and_certify paper-map1 100 RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "plan_and_certify:\n${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "examples/cpp/plan_and_certify failed: ${rc}")
endif()
