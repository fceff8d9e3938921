# Benchmark programs: they print measurements and are not run by ctest.
add_executable(bench_variants bench_variants.cpp)
target_link_libraries(bench_variants PRIVATE phongc_pipeline phongc_values phongc_load CLI11::CLI11 fmt::fmt)

add_executable(bench_optimise bench_optimise.cpp)
target_link_libraries(bench_optimise PRIVATE phongc_pipeline CLI11::CLI11 fmt::fmt)

add_executable(bench_accuracy bench_accuracy.cpp)
target_compile_definitions(bench_accuracy PRIVATE PHONGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_accuracy PRIVATE phongc_pipeline phongc_values phongc_load CLI11::CLI11 fmt::fmt)

# Randomised differential testing, the long run (tests/integration runs a short one).
add_executable(fuzz_scenes fuzz_scenes.cpp)
target_link_libraries(fuzz_scenes PRIVATE phongc_pipeline CLI11::CLI11 fmt::fmt)
target_include_directories(fuzz_scenes PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Frame time through the graphics pipeline, baked vs run-time vs uber.
add_executable(bench_frames bench_frames.cpp)
target_link_libraries(bench_frames PRIVATE phongc_pipeline phongc_values phongc_mesh CLI11::CLI11 fmt::fmt)
