# One program for the folder (lwrl_test_suite), a ctest entry per test file.
lwrl_test_suite(test_policies TORCH LIBS lwrl_policies
  TESTS test_gaussian_policy.cpp test_baseline.cpp test_policy_export.cpp test_transfer.cpp)

# The export test writes policy.pt and its expected actions for the Python check (a fixture).
set(export_dir ${CMAKE_CURRENT_BINARY_DIR}/export_fixture)
set_tests_properties(test_policy_export PROPERTIES
  ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR};LWRL_EXPORT_DIR=${export_dir}"
  FIXTURES_SETUP policy_export)
add_test(NAME test_policy_export_python
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_exported_policy.py ${export_dir})
set_tests_properties(test_policy_export_python PROPERTIES
  FIXTURES_REQUIRED policy_export SKIP_RETURN_CODE 77)
