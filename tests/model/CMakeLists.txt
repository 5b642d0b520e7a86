uuvtrack_add_test(NAME test_model
  SOURCES test_math.cpp
  LABELS model)
