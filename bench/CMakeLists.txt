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

# Building 64 scenes: a process per scene, the stock tools, the batch, the library, the cache.
add_executable(bench_builds bench_builds.cpp)
target_compile_definitions(bench_builds PRIVATE PHONGC_EXECUTABLE="$<TARGET_FILE:phongc>")
target_link_libraries(bench_builds PRIVATE phongc_library phongc_pipeline CLI11::CLI11 fmt::fmt)
target_include_directories(bench_builds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(bench_builds phongc)  # It runs the executable: keep it current.
