phongc_test(test_common SOURCES diagnostic_test.cpp atomic_output_test.cpp float_format_test.cpp json_pointer_test.cpp LIBS phongc_common)
target_include_directories(test_common PRIVATE ${PROJECT_SOURCE_DIR}/tests)
