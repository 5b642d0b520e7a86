# include/uuvtrack/dynamics/: the paper's model and Fossen's general model, by reference data,
# property and hand-worked cases; every class instantiated (label `dynamics`).
find_package(nlohmann_json 3 REQUIRED)
uuvtrack_add_test(NAME test_dynamics
  SOURCES test_model_properties.cpp test_model_hand.cpp test_general_model.cpp
          test_instantiation.cpp
  LABELS dynamics
  LIBS nlohmann_json::nlohmann_json)

# Its own executable: this TU replaces the global operator new and compiles Eigen with
# EIGEN_RUNTIME_NO_MALLOC, neither of which may leak into other tests.
uuvtrack_add_test(NAME test_dynamics_nomalloc
  SOURCES test_nomalloc.cpp
  LABELS dynamics)
