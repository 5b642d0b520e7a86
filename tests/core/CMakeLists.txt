# include/uuvtrack/core/: the scalar helpers (label `core`).
uuvtrack_add_test(NAME test_core
  SOURCES test_math.cpp
  LABELS core)
