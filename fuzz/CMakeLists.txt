# Each fuzz/<name>_fuzz.cpp defines LLVMFuzzerTestOneInput and is built twice:
#  - fuzz_replay_<name>: replays fuzz/corpus/<name>/* (and fuzz/regressions/<name>/*) through the
#    harness with any compiler; registered in CTest, so every corpus input is a regression test;
#  - fuzz_<name>: the libFuzzer target, only when AUVPLAN_FUZZ=ON with clang (see docs/fuzzing.md).
# The interval_kernel harness checks enclosures against the exact oracles of the property tests
# (GMP rationals, MPFR), so every harness links them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZ_MPFR REQUIRED IMPORTED_TARGET mpfr gmp)
file(GLOB harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(harness IN LISTS harnesses)
  get_filename_component(stem ${harness} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${stem})
  # The route-file harness fuzzes a reader of the CLI (src/cli is not part of the library).
  set(extra_sources "")
  if(name STREQUAL "route_file")
    set(extra_sources ${PROJECT_SOURCE_DIR}/src/cli/route_file.cpp)
  endif()
  add_executable(fuzz_replay_${name} ${harness} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp ${extra_sources})
  target_include_directories(fuzz_replay_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_replay_${name} PRIVATE auvplan::auvplan CGAL::CGAL fcl ccd Eigen3::Eigen
                                                    nlohmann_json::nlohmann_json netCDF::netcdf PkgConfig::FUZZ_MPFR)
  auvplan_strict_warnings(fuzz_replay_${name})
  add_test(NAME fuzz_replay_${name}
           COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  if(AUVPLAN_FUZZ)
    add_executable(fuzz_${name} ${harness} ${extra_sources})
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(fuzz_${name} PRIVATE auvplan::auvplan CGAL::CGAL fcl ccd Eigen3::Eigen
                                               nlohmann_json::nlohmann_json netCDF::netcdf PkgConfig::FUZZ_MPFR)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
