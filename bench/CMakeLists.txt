# Benchmark programs: they print measurements and are not run by ctest.
add_executable(bench_variants bench_variants.cpp)
target_link_libraries(bench_variants PRIVATE phongc_pipeline phongc_values phongc_load CLI11::CLI11 fmt::fmt)
