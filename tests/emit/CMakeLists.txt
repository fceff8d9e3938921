phongc_test(test_emit SOURCES emit_test.cpp glsl_literal_test.cpp LIBS phongc_emit phongc_compile phongc_optimise)
target_include_directories(test_emit PRIVATE ${PROJECT_SOURCE_DIR}/tests)
