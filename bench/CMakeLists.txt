# Benchmark programs: they print measurements and are not run by ctest.
add_executable(bench_variants bench_variants.cpp)
target_link_libraries(bench_variants PRIVATE phongc_pipeline phongc_values phongc_load CLI11::CLI11 fmt::fmt)

add_executable(bench_accuracy bench_accuracy.cpp)
target_compile_definitions(bench_accuracy PRIVATE PHONGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_accuracy PRIVATE phongc_pipeline phongc_values phongc_load phongc_report CLI11::CLI11
                      fmt::fmt)
