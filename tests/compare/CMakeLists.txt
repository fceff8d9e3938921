phongc_test(test_compare SOURCES compare_test.cpp metrics_test.cpp verdict_test.cpp LIBS phongc_compare phongc_reference phongc_values)
target_include_directories(test_compare PRIVATE ${PROJECT_SOURCE_DIR}/tests)
