phongc_stage(graph SOURCES graph.cpp lower.cpp PUBLIC phongc_analyse phongc_common PRIVATE fmt::fmt)
