# rga_bench: one google-benchmark binary from every bench/*.cpp (not a ctest:
# timings are measured, not asserted). It links benchmark::benchmark, not
# benchmark_main, so exactly one of the files must contain BENCHMARK_MAIN().
# Build it optimised (e.g. -DCMAKE_BUILD_TYPE=Release) before quoting numbers.
find_package(benchmark REQUIRED)

file(GLOB rga_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(rga_bench_sources)
  add_executable(rga_bench ${rga_bench_sources})
  target_link_libraries(rga_bench PRIVATE rga_test_support benchmark::benchmark)
else()
  message(STATUS "rga: no bench/*.cpp yet, rga_bench not defined")
endif()
