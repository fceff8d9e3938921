# The C++ library (phongc/phongc.hpp): builds, diagnostics, threads, the cache.
phongc_test(test_api SOURCES compiler_test.cpp cache_test.cpp
  LIBS phongc::library phongc_load phongc_pipeline nlohmann_json::nlohmann_json)
