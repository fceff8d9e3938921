# Header-only: the scene as the loader returns it.
phongc_stage(scene PUBLIC phongc_common)
