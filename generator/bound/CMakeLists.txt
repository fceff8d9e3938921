phongc_stage(bound SOURCES bound.cpp DEPENDS phongc_analyse phongc_graph phongc_scene)
