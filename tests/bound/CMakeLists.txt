phongc_test(test_bound SOURCES bound_test.cpp LIBS phongc_bound phongc_compare)
target_include_directories(test_bound PRIVATE ${PROJECT_SOURCE_DIR}/tests)
