phongc_test(test_graph SOURCES graph_test.cpp LIBS phongc_graph phongc_analyse)
target_include_directories(test_graph PRIVATE ${PROJECT_SOURCE_DIR}/tests)
