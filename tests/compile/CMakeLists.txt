phongc_test(test_compile SOURCES compile_test.cpp LIBS phongc_compile)
