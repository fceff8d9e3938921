# reference.h is header-only and templated on the scalar; the library holds
# the 113-bit oracle (Boost.Multiprecision, header-only) and the fp16 rounding.
find_package(Boost 1.74 REQUIRED)
phongc_stage(reference SOURCES oracle.cpp half.cpp PUBLIC phongc_scene Boost::headers PRIVATE phongc_common)
