# Google Benchmark programs: speed is measured here, never in a timed test.
add_executable(wedge_bench coverage_bench.cpp)
target_link_libraries(wedge_bench PRIVATE wedge_lutgen benchmark::benchmark)

add_executable(meshprep_bench meshprep_bench.cpp)
target_link_libraries(meshprep_bench PRIVATE wedge_meshprep wedge_test_fixtures meshoptimizer::meshoptimizer benchmark::benchmark)
