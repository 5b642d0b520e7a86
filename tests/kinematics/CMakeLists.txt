# include/uuvtrack/kinematics/: J(eta) against Fossen's reference vectors (tests/data/) and by
# property (label `kinematics`).
find_package(nlohmann_json 3 REQUIRED)
uuvtrack_add_test(NAME test_kinematics
  SOURCES test_kinematics_reference.cpp test_kinematics_properties.cpp
  LABELS kinematics
  LIBS nlohmann_json::nlohmann_json)
