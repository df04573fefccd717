# Each *.cpp here is one Google Benchmark program (bench_<name>); see docs/performance.md.
find_package(benchmark REQUIRED)
# pagmo2 is the peer optimiser of the end-to-end comparison (bench/peer_comparison.cpp).
find_package(pagmo 2.18 REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(bench_${name} PRIVATE auvplan::auvplan benchmark::benchmark CGAL::CGAL fcl ccd
                                              Eigen3::Eigen Pagmo::pagmo nlohmann_json::nlohmann_json)
  # The source tree, so that the benchmarks find data/scenarios/*.json from any working directory.
  target_compile_definitions(bench_${name} PRIVATE AUVPLAN_SHARED_DATA_DIR="${AUVPLAN_SHARED_DATA_DIR}"
                                                   AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  auvplan_strict_warnings(bench_${name})
endforeach()
