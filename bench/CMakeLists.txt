# Google Benchmark suite for the hot paths and the whole workloads (docs/performance.md).
add_executable(swarmbuild_bench hot_paths_bench.cpp workload_bench.cpp)
target_compile_options(swarmbuild_bench PRIVATE ${SWARMBUILD_WARNINGS})
target_link_libraries(swarmbuild_bench PRIVATE swarmbuild::render benchmark::benchmark benchmark::benchmark_main)
