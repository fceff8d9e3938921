# Filled in by the benchmark programs.
