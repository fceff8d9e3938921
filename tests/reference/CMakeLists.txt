phongc_test(test_reference SOURCES reference_test.cpp oracle_test.cpp half_test.cpp LIBS phongc_reference)
target_include_directories(test_reference PRIVATE ${PROJECT_SOURCE_DIR}/tests)
