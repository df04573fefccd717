# Every *.cpp in a test folder is one test executable, registered with CTest through
# gtest_discover_tests; the folder names the kind of test (see docs/testing.md).
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(pugixml REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
include(GoogleTest)
# The MPI launcher for the sweep test (docs/sweep.md#mpi); empty when the CLI was built without MPI.
set(AUVPLAN_TEST_MPIRUN "")
if(AUVPLAN_MPI_ENABLED AND MPIEXEC_EXECUTABLE)
  set(AUVPLAN_TEST_MPIRUN "${MPIEXEC_EXECUTABLE}")
endif()


function(auvplan_add_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  foreach(source IN LISTS sources)
    get_filename_component(name ${source} NAME_WE)
    set(target ${folder}_${name})
    add_executable(${target} ${source})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${target} PRIVATE auvplan::auvplan GTest::gtest_main GTest::gmock rapidcheck
                                            rapidcheck_gtest CGAL::CGAL PkgConfig::MPFR fcl ccd Eigen3::Eigen
                                            nlohmann_json::nlohmann_json netCDF::netcdf pugixml::pugixml)
    target_compile_definitions(${target} PRIVATE
      AUVPLAN_SHARED_DATA_DIR="${AUVPLAN_SHARED_DATA_DIR}"
      AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      AUVPLAN_CLI_PATH="$<TARGET_FILE:auvplan>"
      AUVPLAN_MPIRUN="${AUVPLAN_TEST_MPIRUN}")
    auvplan_strict_warnings(${target})
    # The tests compile the library's inline rounding code (src/evaluation/*.hpp) as the library does.
    auvplan_strict_floating_point(${target})
    # Tests of parallel code (file names with "parallel", "thread", "determinism", "golden" or "monte_carlo") also carry the
    # label "threads", which the ThreadSanitizer run in tools/test-hardening.sh selects.
    set(labels ${folder})
    if(name MATCHES "parallel|thread|determinism|golden|monte_carlo")
      list(APPEND labels threads)
    endif()
    # gtest_discover_tests flattens a list value in PROPERTIES (https://gitlab.kitware.com/cmake/cmake/-/issues/17812: "LABELS unit
    # threads" made "threads" a property name, so no test carried the label), so the labels are set
    # by a script CTest includes after the discovered tests, on the list of their names.
    set(labels_script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
    file(WRITE ${labels_script}
         "if(DEFINED ${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${labels}\")\nendif()\n")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_LIST ${target}_TESTS)
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_script})
  endforeach()
endfunction()

foreach(folder unit property reference integration)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
    auvplan_add_test_folder(${folder})
  endif()
endforeach()

# The consumer test: install this build into a scratch prefix, then configure, build and run a
# tiny project that finds it with find_package(auvplan CONFIG).
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
    -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_find_package PROPERTIES LABELS consumer TIMEOUT 600)
