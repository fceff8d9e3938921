phongc_test(test_values SOURCES held_test.cpp LIBS phongc_values phongc_reference)
target_include_directories(test_values PRIVATE ${PROJECT_SOURCE_DIR}/tests)
