cmake_minimum_required(VERSION 3.25)
project(auvplan VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Rigorous 3-D route planning for AUVs in interval currents")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AUVPLAN_BUILD_TESTS "Build the test suite" ON)
option(AUVPLAN_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
option(AUVPLAN_SANITIZE "Build everything with ASan and UBSan" OFF)
option(AUVPLAN_FUZZ "Build libFuzzer targets (clang only); instruments the whole build" OFF)
option(AUVPLAN_BUILD_SHARED "Also build the shared library libauvplan.so with auvplan.pc (docs/integration.md)" ON)

set(AUVPLAN_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real ocean data read in place by the integration tests and benchmarks (skipped when absent)")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AuvplanWarnings)
include(GNUInstallDirs)

# Order matters: Eigen in config mode before CGAL, or CGAL's FindEigen3 shadows it and fcl fails
# to configure (docs/design/conventions.md#packaging-traps).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(ccd 2.0 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(tl-expected REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 2.0 REQUIRED)
find_package(netCDF REQUIRED)
find_package(Threads REQUIRED)
find_package(PROJ REQUIRED CONFIG)
find_package(valijson REQUIRED)
# GeographicLib 2.1 on Debian ships only a find module with plain variables.
find_library(AUVPLAN_GEOGRAPHICLIB_LIBRARY GeographicLib REQUIRED)

if(AUVPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AUVPLAN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(AUVPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the trusted kernel --------------------------------------------------------------------
# Sources are globbed per folder so that a new kernel file needs no edit here; CONFIGURE_DEPENDS
# re-runs the glob at build time.
file(GLOB AUVPLAN_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp)
add_library(auvplan_geometry STATIC ${AUVPLAN_GEOMETRY_SOURCES})
add_library(auvplan::geometry ALIAS auvplan_geometry)
set_target_properties(auvplan_geometry PROPERTIES EXPORT_NAME geometry OUTPUT_NAME auvplan_geometry
                                                  POSITION_INDEPENDENT_CODE ON)
target_include_directories(auvplan_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(auvplan_geometry PUBLIC cxx_std_20)
target_link_libraries(auvplan_geometry PUBLIC tl::expected PRIVATE CGAL::CGAL fcl ccd Eigen3::Eigen)
auvplan_strict_warnings(auvplan_geometry)
auvplan_strict_floating_point(auvplan_geometry)

# ---- everything else -------------------------------------------------------------------------
file(GLOB_RECURSE AUVPLAN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER AUVPLAN_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(auvplan_core STATIC ${AUVPLAN_CORE_SOURCES})
add_library(auvplan::auvplan ALIAS auvplan_core)
set_target_properties(auvplan_core PROPERTIES EXPORT_NAME auvplan OUTPUT_NAME auvplan
                                              POSITION_INDEPENDENT_CODE ON)
target_include_directories(auvplan_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(auvplan_core PUBLIC auvplan::geometry Threads::Threads
                                   PRIVATE nlohmann_json::nlohmann_json netCDF::netcdf PROJ::proj valijson
                                           ${AUVPLAN_GEOGRAPHICLIB_LIBRARY})
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE AUVPLAN_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AUVPLAN_GIT_REVISION)
  set(AUVPLAN_GIT_REVISION unknown)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "AUVPLAN_VERSION=\"${PROJECT_VERSION}\";AUVPLAN_VERSION_MAJOR=${PROJECT_VERSION_MAJOR};AUVPLAN_VERSION_MINOR=${PROJECT_VERSION_MINOR};AUVPLAN_VERSION_PATCH=${PROJECT_VERSION_PATCH};AUVPLAN_GIT_REVISION=\"${AUVPLAN_GIT_REVISION}\"")
auvplan_strict_warnings(auvplan_core)
# The library's own rounding arguments (the evaluator's fast bounds, the certifier's sweeps, the
# seabed and curve bounds, the current envelopes, navigation times) are written for the same
# arithmetic as the kernel's: every translation unit of src/ gets the kernel's strict flags, after
# any flags the user adds, so that -march=native cannot contract them into FMAs
# (docs/architecture.md, "The trusted boundary").
auvplan_strict_floating_point(auvplan_core)

file(GLOB AUVPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
# MPI is optional (docs/sweep.md#mpi): with it, `mpirun -np N auvplan sweep ...` spreads a sweep's jobs over
# the ranks; without it the tool is the same except that it refuses to run as one of several ranks.
# Only the CLI links MPI: the library never depends on it.
set(AUVPLAN_WITH_MPI AUTO CACHE STRING "Build the CLI's MPI sweep transport: AUTO (if found), ON, OFF")
set_property(CACHE AUVPLAN_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
set(AUVPLAN_MPI_ENABLED OFF)
if(NOT AUVPLAN_WITH_MPI STREQUAL "OFF")
  if(AUVPLAN_WITH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS C)
  else()
    find_package(MPI QUIET COMPONENTS C)
  endif()
  if(MPI_C_FOUND)
    set(AUVPLAN_MPI_ENABLED ON)
  endif()
endif()
if(NOT AUVPLAN_MPI_ENABLED)
  list(FILTER AUVPLAN_CLI_SOURCES EXCLUDE REGEX "/src/cli/sweep_mpi\\.cpp$")
endif()
message(STATUS "auvplan: MPI sweep transport ${AUVPLAN_MPI_ENABLED}")
add_executable(auvplan ${AUVPLAN_CLI_SOURCES})
target_include_directories(auvplan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(auvplan PRIVATE auvplan::auvplan CLI11::CLI11 nlohmann_json::nlohmann_json)
if(AUVPLAN_MPI_ENABLED)
  target_link_libraries(auvplan PRIVATE MPI::MPI_C)
  # The C API only: the deprecated C++ bindings would need libmpi_cxx.
  target_compile_definitions(auvplan PRIVATE AUVPLAN_WITH_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
# Where `auvplan plan --plots` finds the figure tool: the source tree for a build tree, the
# installed share directory otherwise (AUVPLAN_PLOT_TOOL overrides both at run time).
target_compile_definitions(auvplan PRIVATE
  AUVPLAN_SOURCE_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools"
  AUVPLAN_INSTALLED_TOOLS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/auvplan")
auvplan_strict_warnings(auvplan)

# ---- shared library ----------------------------------------------------------------------------
# libauvplan.so: the two static libraries linked whole into one shared object, SONAME by major
# version (libauvplan.so.0), exporting only the API (cmake/auvplan.map: auvplan_* and
# namespace auvplan); its dependencies are linked in and hidden. Not under the sanitizers or the
# fuzzer instrumentation (their runtimes are for executables).
if(AUVPLAN_BUILD_SHARED AND NOT AUVPLAN_SANITIZE AND NOT AUVPLAN_FUZZ)
  add_library(auvplan_shared SHARED ${CMAKE_CURRENT_SOURCE_DIR}/cmake/shared_library.c)
  set_target_properties(auvplan_shared PROPERTIES OUTPUT_NAME auvplan VERSION ${PROJECT_VERSION}
                                                  SOVERSION ${PROJECT_VERSION_MAJOR} LINKER_LANGUAGE CXX
                                                  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/auvplan.map)
  target_link_libraries(auvplan_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,auvplan_core>"
                                               "$<LINK_LIBRARY:WHOLE_ARCHIVE,auvplan_geometry>")
  # auvplan_core's own link interface names auvplan_geometry without a feature: whole archive too.
  set_property(TARGET auvplan_shared PROPERTY LINK_LIBRARY_OVERRIDE_auvplan_geometry WHOLE_ARCHIVE)
  target_link_options(auvplan_shared PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/auvplan.map"
                                             "LINKER:--no-undefined")
  install(TARGETS auvplan_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(RELATIVE_PATH AUVPLAN_PC_PREFIX_FROM_PCFILEDIR "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" AUVPLAN_PC_PREFIX_FROM_PCFILEDIR "${AUVPLAN_PC_PREFIX_FROM_PCFILEDIR}")
  configure_file(cmake/auvplan.pc.in ${CMAKE_CURRENT_BINARY_DIR}/auvplan.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/auvplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()

# ---- install and package config --------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS auvplan_geometry auvplan_core EXPORT auvplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS auvplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS tools/auvplan_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/auvplan)
install(DIRECTORY include/auvplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT auvplanTargets NAMESPACE auvplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvplan)
configure_package_config_file(cmake/auvplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/auvplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvplan)

if(AUVPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUVPLAN_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
if(AUVPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
