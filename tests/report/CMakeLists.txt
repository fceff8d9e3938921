phongc_test(test_report SOURCES plot_test.cpp LIBS phongc_report)
