phongc_test(test_analyse SOURCES analyse_test.cpp LIBS phongc_analyse)
target_include_directories(test_analyse PRIVATE ${PROJECT_SOURCE_DIR}/tests)
