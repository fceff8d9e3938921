phongc_test(test_run SOURCES run_test.cpp LIBS phongc_run phongc_compile)
