phongc_stage(graph SOURCES graph.cpp lower.cpp DEPENDS phongc_common phongc_analyse fmt::fmt)
