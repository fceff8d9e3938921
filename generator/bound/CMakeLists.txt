find_package(Boost 1.74 REQUIRED)
# bound.cpp: the stage's functions. walk.h: the walk compiled (compile_walk.cpp) and run (run_walk.cpp);
# operations.h, leaves.h, interval.h and precision.h: what each of its steps computes. Private headers
# beside the sources, as in mesh/.
phongc_stage(bound SOURCES bound.cpp compile_walk.cpp run_walk.cpp operations.cpp leaves.cpp
  PUBLIC phongc_analyse phongc_graph phongc_scene PRIVATE phongc_common Boost::headers)
